// Listing 7 of the Slang paper: composite lighting environments defined with generics. LightArray holds a
// homogeneous array of up to N lights (N a generic value parameter); LightPair composes two environments.
// The methods are written as in the paper (`Surface surface`), and the composite type of section 4.3 is
// named with a typedef.

struct LightArray<L : ILightEnv, let N : int> : ILightEnv
{
    L lights[N];
    int lightCount;
    float3 illuminate(Surface surface, float3 wo)
    {
        float3 result = 0;
        for(int i = 0; i < lightCount; i++)
            result += lights[i].illuminate(surface, wo);
        return result;
    }
}

struct LightPair<H : ILightEnv, T : ILightEnv> : ILightEnv
{
    H head;
    T tail;
    float3 illuminate(Surface surface, float3 wo)
    {
        return head.illuminate(surface, wo)
            + tail.illuminate(surface, wo);
    }
}

typedef LightPair<CascadedShadowMap<DirectionalLight>, LightArray<PointLight, 16>> SceneLights;
typedef LightArray<DirectionalLight, 16> SixteenSuns;
