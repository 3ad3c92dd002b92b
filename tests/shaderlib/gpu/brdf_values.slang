// The library's BxDFs and lights evaluated on the GPU, one value per word (x 100000, rounded); the
// expectations are computed independently in Python (check_brdf_values.py). Run by facet-run.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
import light_composites;
import frame;

RWStructuredBuffer<int> outputBuffer;

int encode(float x) { return int(round(x * 100000.0)); }

SurfaceGeometry flatGeometry() {
    SurfaceGeometry g;
    g.position = float3(0.0, 0.0, 0.0);
    g.normal = float3(0.0, 1.0, 0.0);
    g.uv = float2(0.0, 0.0);
    g.tangent = float4(1.0, 0.0, 0.0, 1.0);
    return g;
}

DirectionalLight sunFrom(float3 towardsLight, float intensity) {
    DirectionalLight d;
    d.direction = -towardsLight;
    d.intensity = intensity;
    d.color = float3(1.0, 1.0, 1.0);
    return d;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    SurfaceGeometry g = flatGeometry();
    float3 up = float3(0.0, 1.0, 0.0);
    float3 at60 = float3(sqrt(0.75), 0.5, 0.0);
    float3 wo45 = float3(-sqrt(0.5), sqrt(0.5), 0.0);

    // 0: Lambertian albedo 1 under ambient 1 reflects 1.
    Lambertian white;
    white.albedo = float3(1.0, 1.0, 1.0);
    AmbientLight ambient;
    ambient.color = float3(1.0, 1.0, 1.0);
    outputBuffer[0] = encode(ambient.illuminate(white, g, up).x);
    // 1: Lambertian 0.5 under a sun of 2 lux at 60 degrees from the normal.
    Lambertian halfGrey;
    halfGrey.albedo = float3(0.5, 0.5, 0.5);
    outputBuffer[1] = encode(sunFrom(at60, 2.0).illuminate(halfGrey, g, up).x);
    // 2: GGX f0 0.04, roughness 0.5, light and view along the normal.
    GgxSpecular ggx;
    ggx.f0 = float3(0.04, 0.04, 0.04);
    ggx.roughness = 0.5;
    outputBuffer[2] = encode(sunFrom(up, 1.0).illuminate(ggx, g, up).x);
    // 3: the same lobe, light at 60 degrees, view at 45 degrees on the other side.
    outputBuffer[3] = encode(sunFrom(at60, 1.0).illuminate(ggx, g, wo45).x);
    // 4, 5: metallic-roughness, metal, base color (1, 0.5, 0.25), roughness 0.3, same directions (red, blue).
    MetallicRoughness metal;
    metal.baseColor = float3(1.0, 0.5, 0.25);
    metal.metallic = 1.0;
    metal.roughness = 0.3;
    metal.occlusion = 1.0;
    float3 m = sunFrom(at60, 1.0).illuminate(metal, g, wo45);
    outputBuffer[4] = encode(m.x);
    outputBuffer[5] = encode(m.z);
    // 6: dielectric metallic-roughness (diffuse and 4% specular) at the same directions.
    MetallicRoughness plastic;
    plastic.baseColor = float3(0.8, 0.8, 0.8);
    plastic.metallic = 0.0;
    plastic.roughness = 0.7;
    plastic.occlusion = 1.0;
    outputBuffer[6] = encode(sunFrom(at60, 1.0).illuminate(plastic, g, wo45).x);
    // 7: point light 2 m above, 100 cd, range 4: 100 / 4 * (1 - (1/2)^4)^2 on Lambertian albedo 1 (/ pi).
    PointLight p;
    p.position = float3(0.0, 2.0, 0.0);
    p.range = 4.0;
    p.color = float3(1.0, 1.0, 1.0);
    p.intensity = 100.0;
    outputBuffer[7] = encode(p.illuminate(white, g, up).x);
    // 8: spot light 2 m above pointing down at 30 degrees off the point, cone cosines 0.95 .. 0.8.
    SpotLight s;
    s.position = float3(2.0 * tan(0.5235988), 2.0, 0.0);
    s.range = 0.0;
    s.direction = float3(0.0, -1.0, 0.0);
    s.intensity = 100.0;
    s.color = float3(1.0, 1.0, 1.0);
    s.innerConeCos = 0.95;
    s.outerConeCos = 0.8;
    outputBuffer[8] = encode(s.illuminate(white, g, up).x);
    // 9: grazing: view and light in the tangent plane, roughness 0: finite (1) and not negative.
    GgxSpecular mirror;
    mirror.f0 = float3(1.0, 1.0, 1.0);
    mirror.roughness = 0.0;
    float3 graze = sunFrom(float3(1.0, 0.0, 0.0), 1.0).illuminate(mirror, g, float3(-1.0, 0.0, 0.0));
    outputBuffer[9] = (graze.x == graze.x && graze.x >= 0.0 && graze.x < 1e30) ? 1 : 0;
    // 10: light exactly opposite the view (no half vector): finite.
    float3 opposite = sunFrom(up, 1.0).illuminate(mirror, g, -up);
    outputBuffer[10] = (opposite.x == opposite.x && opposite.x < 1e30) ? 1 : 0;
    // 11: the GGX directional albedo at normal incidence (ambient 1), f0 0.04, roughness 0.5.
    outputBuffer[11] = encode(ambient.illuminate(ggx, g, up).x);
    // 12: encodeOutput(1, exposure 1) = (1 - e^-1)^(1/2.2).
    outputBuffer[12] = encode(encodeOutput(float3(1.0, 1.0, 1.0), 1.0).x);
    // 13: a LightPair of the sun and ambient on albedo 0.5 sums them.
    LightPair<DirectionalLight, AmbientLight> pair;
    pair.head = sunFrom(up, 1.0);
    pair.tail = ambient;
    outputBuffer[13] = encode(pair.illuminate(halfGrey, g, up).x);
    // 14: energy: the metal's directional albedo under ambient 1 stays <= 1 (x 100000).
    outputBuffer[14] = encode(ambient.illuminate(metal, g, wo45).x);
    // 15: GlossyBxDF = its two lobes' sum, normal incidence.
    GlossyBxDF glossy;
    glossy.diffuse = halfGrey;
    glossy.specular = ggx;
    outputBuffer[15] = encode(sunFrom(up, 1.0).illuminate(glossy, g, up).x);
}
