float a;
/* this comment // expected-error {{unterminated /* comment}}
never ends
