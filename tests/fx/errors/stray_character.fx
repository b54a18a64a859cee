float a = 1 $ 2; // expected-error {{unexpected character '$'}}
