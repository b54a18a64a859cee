float notATexture;
sampler s2 = sampler_state
{
    Texture = <notATexture>; // expected-error {{'notATexture' is a float, not a texture}}
};
