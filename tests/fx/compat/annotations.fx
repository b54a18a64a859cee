float4 Color < int a = 1, b = 2; string UIName = "Color"; > = {1, 1, 1, 1};
float Amount < const float UIMin = 0; const float UIMax = 1; bool UIVisible = true; > = 0.5;
float3 Dir < float3 UIDefault = {0, 0, 1}; > ;
texture t < string ResourceType = "2D"; string type = "2D"; int width = 256; int height = 256; >;
sampler s = sampler_state { Texture = <t>; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv) * Color * Amount + float4(Dir, 0); }
technique T < string Name = "A"; int Order = 2; > { pass P < string Script = "Draw=Buffer;"; > { PixelShader = compile ps_2_0 PS(); } }
