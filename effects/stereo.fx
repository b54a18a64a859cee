// Local stereo matching on the GPU in the style of the aLive framework the thesis fed (Lu,
// Rogmans et al.): a rectified pair in, dense left and right disparity maps out.
//
//   aLive_PrepareView        each view once: its colour, and in alpha the horizontal gradient
//                            of its grey value (central difference), so the cost pass fetches
//                            one texel per view and disparity.
//   aLive_MatchingCost       per pixel and disparity d: the truncated absolute difference of
//                            colour blended with that of the horizontal gradient,
//                            C(x, d) = (1 - g) min(|L(x) - R(x - d)|, Tc) + g min(|L'(x) - R'(x - d)|, Tg)
//                            (|.| the mean over RGB; ' the central difference of the grey
//                            value). Four disparities per pixel, packed into one float4 plane
//                            (the D3D9-era trick: N disparities take N / 4 planes).
//   aLive_AggregateH/V       a separable box window of (2 r + 1)^2 pixels over each plane.
//   aLive_WinnerLeft/Right   winner-takes-all over the planes one plane a pass, keeping the
//                            best cost, its disparity and the costs either side of it. The
//                            right view's costs are the left's seen from the other image,
//                            C_R(x, d) = C_L(x + d, d), so no second cost volume is built.
//   aLive_Refine             sub-pixel disparity from the parabola through the three costs.
//   aLive_ConsistencyCheck   left-right check: a left disparity survives when the right view's
//                            disparity at x - d agrees within `consistency` pixels
//                            (aLive_ConsistencyCheckRight: the right view's, against x + d).
//   aLive_FillHoles          each rejected pixel takes the smaller (farther) of the nearest
//                            accepted disparities to its left and right on the scanline:
//                            occlusions belong to the background.
// Disparities are in pixels of the processed image; rejected pixels carry -1 until filled.
#include "common.fxh"

texture leftImage;
texture rightImage;
texture costPlanes;      // the plane being aggregated or searched
texture previousPlanes;  // the plane before it: its .w is the cost at disparityBase - 1
texture winnerImage;     // the running winner: (cost, disparity, cost at d - 1, cost at d + 1)
texture leftDisparity;
texture rightDisparity;

float disparityBase = 0;        // the first of the plane's four disparities
float disparityCount = 64;      // disparities 0 .. count - 1 are searched (planes round up)
float colourTruncation = 0.04;  // Tc
float gradientTruncation = 0.008;  // Tg
float gradientWeight = 0.9;     // g
int aggregationRadius = 4;      // r
float consistency = 1.0;        // pixels
int holeSearch = 128;           // pixels searched either side for an accepted disparity

#define POINT_CLAMP(name, tex) sampler name = sampler_state { Texture = <tex>; MipFilter = NONE; \
    MinFilter = POINT; MagFilter = POINT; AddressU = CLAMP; AddressV = CLAMP; }
POINT_CLAMP(leftSampler, leftImage);
POINT_CLAMP(rightSampler, rightImage);
POINT_CLAMP(costSampler, costPlanes);
POINT_CLAMP(previousSampler, previousPlanes);
POINT_CLAMP(winnerSampler, winnerImage);
POINT_CLAMP(leftDisparitySampler, leftDisparity);
POINT_CLAMP(rightDisparitySampler, rightDisparity);

static const float kNoCost = 1e6;

// Texture coordinate of pixel p (pixel centres at integers, as D3D9 addresses them).
float2 uvOf(float2 p) { return (p + 0.5) * texelSize; }
float2 pixelOf(VS_OUTPUT_STD v) { return v.texelCoordinate * imageSize - 0.5; }

float greyAt(sampler s, float2 p) { return dot(tex2Dlod(s, float4(uvOf(p), 0, 0)).rgb, float3(0.299, 0.587, 0.114)); }

PS_OUTPUT_STD ps_prepareView(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = pixelOf(v);
    float gradient = 0.5 * (greyAt(clampSampler0, p + float2(1, 0)) - greyAt(clampSampler0, p - float2(1, 0)));
    o.computedValue = float4(tex2D(clampSampler0, v.texelCoordinate).rgb, gradient);
    return o;
}

float matchingCost(float2 p, float d)
{
    float2 q = p - float2(d, 0);
    if (d >= disparityCount) return kNoCost;
    if (q.x < 0) return colourTruncation * (1 - gradientWeight) + gradientTruncation * gradientWeight;
    // Prepared views: colour in rgb, gradient in a.
    float4 difference = abs(tex2Dlod(leftSampler, float4(uvOf(p), 0, 0)) - tex2Dlod(rightSampler, float4(uvOf(q), 0, 0)));
    float colour = min(dot(difference.rgb, float3(1, 1, 1)) / 3, colourTruncation);
    float gradient = min(difference.a, gradientTruncation);
    return (1 - gradientWeight) * colour + gradientWeight * gradient;
}

PS_OUTPUT_STD ps_matchingCost(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = pixelOf(v);
    o.computedValue = float4(matchingCost(p, disparityBase), matchingCost(p, disparityBase + 1),
                             matchingCost(p, disparityBase + 2), matchingCost(p, disparityBase + 3));
    return o;
}

float4 boxMean(VS_OUTPUT_STD v, float2 step)
{
    float2 p = pixelOf(v);
    float4 sum = 0;
    for (int i = -aggregationRadius; i <= aggregationRadius; i++)
        sum += tex2Dlod(costSampler, float4(uvOf(p + i * step), 0, 0));
    return sum / (2 * aggregationRadius + 1);
}

PS_OUTPUT_STD ps_aggregateH(VS_OUTPUT_STD v) { PS_OUTPUT_STD o; o.computedValue = boxMean(v, float2(1, 0)); return o; }
PS_OUTPUT_STD ps_aggregateV(VS_OUTPUT_STD v) { PS_OUTPUT_STD o; o.computedValue = boxMean(v, float2(0, 1)); return o; }

// One plane's four costs into the running winner. `before` is the cost at disparityBase - 1
// (-1 when there is none); a winner whose right neighbour was in this plane gets it now.
float4 takeWinner(float4 winner, float4 costs, float before)
{
    if (disparityBase < 0.5) winner = float4(kNoCost, -1, -1, -1);
    if (winner.y == disparityBase - 1 && winner.w < 0) winner.w = costs.x;
    float previous = before;
    for (int k = 0; k < 4; k++)
    {
        float c = costs[k];
        if (c < winner.x)
            winner = float4(c, disparityBase + k, previous, k < 3 ? costs[min(k + 1, 3)] : -1);
        previous = c;
    }
    return winner;
}

PS_OUTPUT_STD ps_winnerLeft(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 uv = v.texelCoordinate;
    float before = disparityBase < 0.5 ? -1 : tex2D(previousSampler, uv).w;
    o.computedValue = takeWinner(tex2D(winnerSampler, uv), tex2D(costSampler, uv), before);
    return o;
}

// The right view's cost at x for disparity d is the left's at x + d; beyond the left image's
// right edge there is none.
float rightViewCost(sampler planes, float2 p, float d, int k)
{
    float2 q = p + float2(d, 0);
    if (q.x > imageSize.x - 1) return kNoCost;
    return tex2Dlod(planes, float4(uvOf(q), 0, 0))[k];
}

PS_OUTPUT_STD ps_winnerRight(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = pixelOf(v);
    float4 costs = float4(rightViewCost(costSampler, p, disparityBase, 0),
                          rightViewCost(costSampler, p, disparityBase + 1, 1),
                          rightViewCost(costSampler, p, disparityBase + 2, 2),
                          rightViewCost(costSampler, p, disparityBase + 3, 3));
    float before = disparityBase < 0.5 ? -1 : rightViewCost(previousSampler, p, disparityBase - 1, 3);
    o.computedValue = takeWinner(tex2D(winnerSampler, v.texelCoordinate), costs, before);
    return o;
}

PS_OUTPUT_STD ps_refine(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float4 w = tex2D(winnerSampler, v.texelCoordinate);
    float d = w.y;
    if (w.z >= 0 && w.w >= 0 && w.z < kNoCost && w.w < kNoCost)
    {
        float curvature = w.z - 2 * w.x + w.w;
        if (curvature > 0) d += clamp(0.5 * (w.z - w.w) / curvature, -0.5, 0.5);
    }
    o.computedValue = float4(d, w.x, 0, 1);
    return o;
}

PS_OUTPUT_STD ps_consistencyCheck(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = pixelOf(v);
    float d = tex2D(leftDisparitySampler, v.texelCoordinate).x;
    float2 q = float2(floor(p.x - d + 0.5), p.y);
    bool inside = q.x >= 0;
    float dr = inside ? tex2Dlod(rightDisparitySampler, float4(uvOf(q), 0, 0)).x : -1;
    o.computedValue = float4(inside && abs(d - dr) <= consistency ? d : -1, 0, 0, 1);
    return o;
}

PS_OUTPUT_STD ps_consistencyCheckRight(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = pixelOf(v);
    float d = tex2D(rightDisparitySampler, v.texelCoordinate).x;
    float2 q = float2(floor(p.x + d + 0.5), p.y);
    bool inside = q.x <= imageSize.x - 1;
    float dl = inside ? tex2Dlod(leftDisparitySampler, float4(uvOf(q), 0, 0)).x : -1;
    o.computedValue = float4(inside && abs(d - dl) <= consistency ? d : -1, 0, 0, 1);
    return o;
}

PS_OUTPUT_STD ps_fillHoles(VS_OUTPUT_STD v)
{
    PS_OUTPUT_STD o;
    float2 p = pixelOf(v);
    float d = tex2D(leftDisparitySampler, v.texelCoordinate).x;
    if (d < 0)
    {
        float leftFound = -1, rightFound = -1;
        for (int i = 1; i <= holeSearch && (leftFound < 0 || rightFound < 0); i++)
        {
            if (leftFound < 0 && p.x - i >= 0)
                leftFound = tex2Dlod(leftDisparitySampler, float4(uvOf(p - float2(i, 0)), 0, 0)).x;
            if (rightFound < 0 && p.x + i <= imageSize.x - 1)
                rightFound = tex2Dlod(leftDisparitySampler, float4(uvOf(p + float2(i, 0)), 0, 0)).x;
        }
        d = leftFound < 0 ? rightFound : rightFound < 0 ? leftFound : min(leftFound, rightFound);
        d = max(d, 0);
    }
    o.computedValue = float4(d, 0, 0, 1);
    return o;
}

#define STEREO_TECHNIQUE(name, ps) technique name { pass P0 { \
    VertexShader = compile vs_3_0 vs_std(); PixelShader = compile ps_3_0 ps(); } }
STEREO_TECHNIQUE(aLive_PrepareView, ps_prepareView)
STEREO_TECHNIQUE(aLive_MatchingCost, ps_matchingCost)
STEREO_TECHNIQUE(aLive_AggregateH, ps_aggregateH)
STEREO_TECHNIQUE(aLive_AggregateV, ps_aggregateV)
STEREO_TECHNIQUE(aLive_WinnerLeft, ps_winnerLeft)
STEREO_TECHNIQUE(aLive_WinnerRight, ps_winnerRight)
STEREO_TECHNIQUE(aLive_Refine, ps_refine)
STEREO_TECHNIQUE(aLive_ConsistencyCheck, ps_consistencyCheck)
STEREO_TECHNIQUE(aLive_ConsistencyCheckRight, ps_consistencyCheckRight)
STEREO_TECHNIQUE(aLive_FillHoles, ps_fillHoles)
