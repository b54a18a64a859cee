float a;
#if 1 // expected-error {{unterminated conditional directive (missing #endif)}}
float b;
