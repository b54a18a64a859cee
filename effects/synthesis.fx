// View interpolation between the two cameras of a rectified pair (the aLive framework's view
// synthesis), from both views and their disparity maps (effects/stereo.fx):
//
//   aLive_WarpAndBlend  for each pixel x of the virtual camera at viewPosition a (0 = left,
//                       1 = right), the left pixel that lands there is x + a d with d its own
//                       disparity, the right pixel x - (1 - a) d. Each view is searched from
//                       the nearest disparity to the farthest, so the first surface found is the
//                       one in front (occlusions resolved by depth order, as a z-buffer would).
//                       Where both views see the same surface (disparities within
//                       blendTolerance) the colours blend by distance, (1 - a) L + a R;
//                       otherwise the nearer surface wins. Alpha keeps the disparity found, -1
//                       where neither view sees the pixel.
//   aLive_FillViewHoles the pixels no view sees take the colour of the farther of their nearest
//                       seen neighbours on the scanline: disocclusions show background.
// A gather, not a scatter: D3D9 could also splat points with vertex texture fetch, but a
// search per pixel needs no depth buffer and writes every pixel exactly once.
#include "common.fxh"

texture leftImage;
texture rightImage;
texture leftDisparity;
texture rightDisparity;
texture warpedView;

float viewPosition = 0.5;   // a
int disparityCount = 64;    // disparities searched: 0 .. count - 1
float blendTolerance = 1.0; // pixels
bool useLeft = true;        // both by default; one alone shows what that view contributes
bool useRight = true;
int holeSearch = 128;

sampler leftColour = sampler_state { Texture = <leftImage>; MipFilter = NONE; MinFilter = LINEAR;
    MagFilter = LINEAR; AddressU = CLAMP; AddressV = CLAMP; };
sampler rightColour = sampler_state { Texture = <rightImage>; MipFilter = NONE; MinFilter = LINEAR;
    MagFilter = LINEAR; AddressU = CLAMP; AddressV = CLAMP; };
sampler leftDepth = sampler_state { Texture = <leftDisparity>; MipFilter = NONE; MinFilter = POINT;
    MagFilter = POINT; AddressU = CLAMP; AddressV = CLAMP; };
sampler rightDepth = sampler_state { Texture = <rightDisparity>; MipFilter = NONE; MinFilter = POINT;
    MagFilter = POINT; AddressU = CLAMP; AddressV = CLAMP; };
sampler warpedSampler = sampler_state { Texture = <warpedView>; MipFilter = NONE; MinFilter = POINT;
    MagFilter = POINT; AddressU = CLAMP; AddressV = CLAMP; };

float2 uvOf(float2 p) { return (p + 0.5) * texelSize; }

// The surface of one view that lands on virtual pixel p: its disparity (-1: none) and colour.
// `shift` maps a disparity to the source offset (+a for the left view, -(1 - a) for the right).
float4 nearestSurface(sampler colour, sampler depth, float2 p, float shift)
{
    for (int d = disparityCount - 1; d >= 0; d--)
    {
        float2 q = p + float2(shift * d, 0);
        float2 source = float2(floor(q.x + 0.5), q.y);
        if (source.x < 0 || source.x > imageSize.x - 1) continue;
        float ds = tex2Dlod(depth, float4(uvOf(source), 0, 0)).x;
        // The source pixel's own disparity lands it within half a pixel of p.
        if (ds >= 0 && abs((source.x - shift * ds) - p.x) <= 0.5 && abs(ds - d) <= 1.0)
        {
            float2 exact = float2(p.x + shift * ds, p.y);
            return float4(tex2Dlod(colour, float4(uvOf(exact), 0, 0)).rgb, ds);
        }
    }
    return float4(0, 0, 0, -1);
}

PS_OUTPUT_STD ps_warpAndBlend(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = v.texelCoordinate * imageSize - 0.5;
    float a = viewPosition;
    float4 l = useLeft ? nearestSurface(leftColour, leftDepth, p, a) : float4(0, 0, 0, -1);
    float4 r = useRight ? nearestSurface(rightColour, rightDepth, p, -(1 - a)) : float4(0, 0, 0, -1);
    float4 result;
    if (l.a >= 0 && r.a >= 0 && abs(l.a - r.a) <= blendTolerance)
        result = float4(lerp(l.rgb, r.rgb, a), max(l.a, r.a));
    else
        result = l.a >= r.a ? l : r;  // the nearer surface, or the only one (-1 loses)
    o.computedValue = result;
    return o;
}

PS_OUTPUT_STD ps_fillViewHoles(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = v.texelCoordinate * imageSize - 0.5;
    float4 here = tex2D(warpedSampler, v.texelCoordinate);
    if (here.a < 0)
    {
        float4 before = float4(0, 0, 0, -1), after = float4(0, 0, 0, -1);
        for (int i = 1; i <= holeSearch && (before.a < 0 || after.a < 0); i++)
        {
            if (before.a < 0 && p.x - i >= 0) before = tex2Dlod(warpedSampler, float4(uvOf(p - float2(i, 0)), 0, 0));
            if (after.a < 0 && p.x + i <= imageSize.x - 1) after = tex2Dlod(warpedSampler, float4(uvOf(p + float2(i, 0)), 0, 0));
        }
        // The farther (smaller disparity) of the two seen neighbours.
        here = before.a < 0 ? after : after.a < 0 ? before : (before.a <= after.a ? before : after);
    }
    o.computedValue = float4(here.rgb, 1);
    return o;
}

technique aLive_WarpAndBlend
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_warpAndBlend();
    }
}

technique aLive_FillViewHoles
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_fillViewHoles();
    }
}
