// Generic entry points: a compute and a fragment shader generic in what they process; the host picks the
// type arguments when it specializes them. Type parameters appear in parameter blocks, structured buffers
// and the entry point's body.
interface IPostEffect {
    float4 apply(float4 color, float2 uv);
};

struct Vignette : IPostEffect {
    float strength;
    float4 apply(float4 color, float2 uv) {
        float d = length(uv - 0.5);
        return color * (1 - strength * d * d);
    }
};

struct ColorGrade : IPostEffect {
    float3x3 matrix;
    float4 apply(float4 color, float2 uv) { return float4(mul(matrix, color.rgb), color.a); }
};

interface IParticleForce {
    float3 force(float3 position, float3 velocity);
};

struct Gravity : IParticleForce {
    float3 g;
    float3 force(float3 position, float3 velocity) { return g; }
};

struct Drag : IParticleForce {
    float k;
    float3 force(float3 position, float3 velocity) { return -k * velocity; }
};

struct Particle {
    float3 position;
    float3 velocity;
};

Texture2D gScene;
SamplerState gLinear;
RWStructuredBuffer<Particle> gParticles;

[shader("fragment")]
float4 postProcess<E : IPostEffect>(uniform ParameterBlock<E> effect, float2 uv : TEXCOORD0) : SV_Target {
    return effect.apply(gScene.Sample(gLinear, uv), uv);
}

[shader("compute")]
[numthreads(64, 1, 1)]
void integrate<F : IParticleForce>(uniform ParameterBlock<F> force, uniform float dt, uint3 id : SV_DispatchThreadID) {
    Particle p = gParticles[id.x];
    p.velocity += force.force(p.position, p.velocity) * dt;
    p.position += p.velocity * dt;
    gParticles[id.x] = p;
}

// Two effects chained in one specialization: a generic struct as a type argument.
struct Chain<A : IPostEffect, B : IPostEffect> : IPostEffect {
    A first;
    B second;
    float4 apply(float4 color, float2 uv) { return second.apply(first.apply(color, uv), uv); }
};

typedef Chain<Vignette, ColorGrade> DefaultPost;

float4 preview(DefaultPost post, float2 uv) { return post.apply(gScene.Sample(gLinear, uv), uv); }
