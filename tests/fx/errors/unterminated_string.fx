string s = "no closing quote; // expected-error {{unterminated string literal}}
