sampler s2 = sampler_state
{
    Texture = <missingTexture>; // expected-error {{unknown texture 'missingTexture'}}
};
