vector<float, 99999999999999999999> v; // expected-error {{expected a dimension 1..4, found '99999999999999999999'}}
