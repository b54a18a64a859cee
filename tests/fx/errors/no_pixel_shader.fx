#include "common.fxh"
technique T
{
    pass P // expected-error {{pass 'P' has no pixel shader}}
    {
        VertexShader = compile vs_3_0 VS();
    }
}
