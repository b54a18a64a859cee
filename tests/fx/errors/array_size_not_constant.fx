float Count = 4;
uniform int n;
float weights[n]; // expected-error {{array size 'n' is not an integer constant}}
