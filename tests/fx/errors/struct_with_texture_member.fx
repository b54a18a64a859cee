struct Material
{
    float4 color;
    texture albedo; // expected-error {{a struct member cannot be a texture ('albedo' in 'Material')}}
};
