float weights[-2]; // expected-error {{array size must be a positive integer constant}}
