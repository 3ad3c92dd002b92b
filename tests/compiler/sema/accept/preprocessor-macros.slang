// Object-like and function-like macros, conditional compilation, stringizing-free token pasting and
// predefined macros as a shader variant system uses them.
#define MAX_LIGHTS 8
#define PI 3.14159265
#define SQUARE(x) ((x) * (x))
#define LERP3(a, b, t) float3(lerp((a).x, (b).x, t), lerp((a).y, (b).y, t), lerp((a).z, (b).z, t))
#define CONCAT(a, b) a##b
#define USE_SPECULAR 1

#ifndef QUALITY
#define QUALITY 2
#endif

#if QUALITY >= 2 && defined(USE_SPECULAR)
#define SPECULAR_SAMPLES 4
#elif QUALITY == 1
#define SPECULAR_SAMPLES 2
#else
#define SPECULAR_SAMPLES 1
#endif

struct Light {
    float3 position;
    float3 color;
};

cbuffer LightData {
    Light gLights[MAX_LIGHTS];
    int gLightCount;
};

float CONCAT(falloff, Quadratic)(float d) { return 1.0 / max(SQUARE(d), 1e-4); }

float3 shade(float3 p, float3 n) {
    float3 sum = 0;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= gLightCount) break;
        float3 d = gLights[i].position - p;
        sum += gLights[i].color * max(dot(n, normalize(d)), 0.0) * falloffQuadratic(length(d));
    }
#if USE_SPECULAR
    sum *= 1.0 + 0.1 * SPECULAR_SAMPLES;
#endif
#ifdef UNDEFINED_FEATURE
    sum = undefinedFunction(sum);
#endif
    return LERP3(sum, float3(1, 1, 1), 0.05) / PI;
}

#undef SQUARE
int line() { return __LINE__; }
