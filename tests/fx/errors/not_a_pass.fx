technique T
{
    ZEnable = FALSE; // expected-error {{expected 'pass' inside technique, found 'ZEnable'}}
}
