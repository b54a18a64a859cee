texture t;
sampler s2 = sampler_state
{
    Texture = <t>;
    MinFilter = BILINEAR; // expected-error {{unknown value 'BILINEAR' for state 'MinFilter' (expected NONE, POINT, LINEAR}}
};
