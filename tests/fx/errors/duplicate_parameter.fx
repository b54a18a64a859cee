float gain;
float gain; // expected-error {{'gain' is declared twice at file scope}}
