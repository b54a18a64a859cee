fxgroup G // expected-error {{'fxgroup' belongs to Direct3D 11 effects (fx_5_0); a Direct3D 9 effect uses 'technique'}}
{
    technique11 T { pass P { } }
}
