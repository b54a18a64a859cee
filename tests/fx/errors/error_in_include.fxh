// An HLSL error inside an included file is reported here, not in the generated code.
float4 helper(float4 c)
{
    return c * undefined_gain; // expected-error {{'undefined_gain': unknown variable}}
}
