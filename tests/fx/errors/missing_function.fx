#include "common.fxh"
technique T
{
    pass P
    {
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 ps_missing(); // expected-error {{unknown function 'ps_missing' in compile}}
    }
}
