float Amount < string UIName = "a"; float UIMin = 0; string UIName = "b"; > = 0.5; // expected-error {{annotation 'UIName' is given twice}}
