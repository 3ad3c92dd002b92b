// #include of a header next to this file (twice: `#pragma once` keeps one copy), and a macro guard.
#include "include/common.slangh"
#include "include/common.slangh"

#ifndef FULLSCREEN_GUARD
#define FULLSCREEN_GUARD

Texture2D gHdr;
SamplerState gLinear;

float4 tonemap(float2 uv) {
    float3 hdr = gHdr.Sample(gLinear, uv).rgb;
    float3 ldr = toneMapReinhard(hdr);
    return float4(pow(ldr, 1.0 / 2.2), 1.0);
}

float vignette(float2 uv) { return 0.5 + 0.5 * cos(kTwoPi * 0.25 * length(uv - 0.5)); }

#endif
