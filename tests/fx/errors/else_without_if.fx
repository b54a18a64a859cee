float a;
#else // expected-error {{#else without #if}}
float b;
