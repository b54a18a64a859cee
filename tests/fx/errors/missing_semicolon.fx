float a = 1
float b = 2; // expected-error {{expected ';' after the declaration, found 'float'}}
