flaot4 colour; // expected-error {{unknown type 'flaot4'}}
float4 fine;
