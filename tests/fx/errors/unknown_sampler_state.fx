texture t;
sampler s2 = sampler_state
{
    Texture = <t>;
    AdressU = WRAP; // expected-error {{unknown sampler state 'AdressU'; did you mean 'AddressU'?}}
};
