#ifndef QUALITY
#error QUALITY must be defined // expected-error {{#error QUALITY must be defined}}
#endif
