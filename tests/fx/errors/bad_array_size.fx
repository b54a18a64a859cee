float weights[-2]; // expected-error {{array size -2 is out of range (1..65536)}}
