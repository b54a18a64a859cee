pass P { ZEnable = FALSE; } // expected-error {{'pass' outside a technique}}
