float4 c = {1,0,0,1};
float4 PS() : COLOR {
  return c;
}
#define MULTI(a, b) \
  ((a) * (b))
technique T { pass P { PixelShader = compile ps_2_0 PS(); } }