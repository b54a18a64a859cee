float4 Tint = {1,1,1,1};
float4 apply_tint(float4 c) { return c * Tint; }
