float4 PS(float2 uv : TEXCOORD0) : COLOR
{ // expected-error {{unbalanced '{': no matching '}' before the end of the file}}
    return float4(uv, 0, 1);
