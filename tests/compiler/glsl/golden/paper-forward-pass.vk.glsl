#version 450
#extension GL_EXT_control_flow_attributes : require

struct DirectionalLight {
    vec3 direction;
    vec3 intensity;
};

struct PointLight {
    vec3 position;
    vec3 intensity;
};

struct LightArray_9709 {
    int count;
    PointLight[16] lights;
};

struct LightPair_7560 {
    DirectionalLight first;
    LightArray_9709 second;
};

struct QuadLight {
    vec3[4] vertices;
    vec3 intensity;
};

struct LightPair_cb66 {
    LightPair_7560 first;
    QuadLight second;
};

struct SurfaceGeometry {
    vec3 position;
    vec3 normal;
    vec2 uv;
};

struct Lambertian {
    vec3 albedo;
};

struct Camera {
    mat4 viewProj;
    vec3 position;
};

struct LightSample {
    vec3 Li;
    vec3 wi;
};

layout(std140, set = 0, binding = 0) uniform gCamera_Block {
    Camera gCamera;
};

layout(std140, set = 2, binding = 0) uniform lights_Block {
    LightPair_cb66 lights;
};
layout(set = 1, binding = 1) uniform texture2D material_albedoMap;
layout(set = 1, binding = 2) uniform sampler material_sampler;

const float kPi = 3.1415927;
const mat3 kIdentity = mat3(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 0) out vec4 out_target;

int facet_srem(int a, int b) { return sign(a) * (abs(a) % abs(b)); }

Lambertian TexturedLambertian_evalPattern(SurfaceGeometry geom)
{
    Lambertian b;
    b.albedo = texture(sampler2D(material_albedoMap, material_sampler), geom.uv).xyz;
    return b;
}

vec3 Lambertian_eval(Lambertian self, vec3 wo, vec3 wi)
{
    return self.albedo / vec3(kPi);
}

vec3 integrateSingleRay(Lambertian bxdf, SurfaceGeometry geom, vec3 wo, LightSample s)
{
    return (s.Li * Lambertian_eval(bxdf, wo, s.wi)) * vec3(max(0.0, dot(s.wi, geom.normal)));
}

vec3 DirectionalLight_illuminate(DirectionalLight self, Lambertian bxdf, SurfaceGeometry geom, vec3 wo)
{
    LightSample s;
    s.Li = self.intensity;
    s.wi = -self.direction;
    return integrateSingleRay(bxdf, geom, wo, s);
}

vec3 PointLight_illuminate(PointLight self, Lambertian bxdf, SurfaceGeometry geom, vec3 wo)
{
    vec3 delta = self.position - geom.position;
    float d = length(delta);
    LightSample s;
    s.Li = self.intensity / vec3(d * d);
    s.wi = delta / vec3(d);
    return integrateSingleRay(bxdf, geom, wo, s);
}

vec3 LightArray_illuminate(LightArray_9709 self, Lambertian bxdf, SurfaceGeometry geom, vec3 wo)
{
    vec3 sum = vec3(0.0);
    for (int i = 0; i < self.count; i++) {
        sum += PointLight_illuminate(self.lights[i], bxdf, geom, wo);
    }
    return sum;
}

vec3 LightPair_illuminate(LightPair_7560 self, Lambertian bxdf, SurfaceGeometry geom, vec3 wo)
{
    return DirectionalLight_illuminate(self.first, bxdf, geom, wo) + LightArray_illuminate(self.second, bxdf, geom, wo);
}

vec3 LTC_Evaluate(QuadLight light, SurfaceGeometry geom, vec3 wo, mat3 transform)
{
    float sum = 0.0;
    [[unroll]] for (int i = 0; i < 4; i++) {
        vec3 a = normalize(((light.vertices[i] - geom.position) * transform));
        vec3 b = normalize(((light.vertices[facet_srem(i + 1, 4)] - geom.position) * transform));
        float theta = acos(clamp(dot(a, b), -1.0, 1.0));
        sum += cross(a, b).z * (theta / max(sin(theta), 0.0001));
    }
    return (light.intensity * vec3(max(sum, 0.0))) / vec3(2.0 * kPi);
}

vec3 Lambertian_acceptQuadLight(Lambertian self, QuadLight light, SurfaceGeometry geom, vec3 wo)
{
    return (self.albedo / vec3(kPi)) * LTC_Evaluate(light, geom, wo, kIdentity);
}

vec3 QuadLight_illuminate(QuadLight self, Lambertian bxdf, SurfaceGeometry geom, vec3 wo)
{
    return Lambertian_acceptQuadLight(bxdf, self, geom, wo);
}

vec3 LightPair_illuminate_1(LightPair_cb66 self, Lambertian bxdf, SurfaceGeometry geom, vec3 wo)
{
    return LightPair_illuminate(self.first, bxdf, geom, wo) + QuadLight_illuminate(self.second, bxdf, geom, wo);
}

vec4 forwardPass(SurfaceGeometry geom)
{
    vec3 wo = normalize(gCamera.position - geom.position);
    Lambertian pattern = TexturedLambertian_evalPattern(geom);
    vec3 color = LightPair_illuminate_1(lights, pattern, geom, wo);
    return vec4(color, 1.0);
}

void main()
{
    SurfaceGeometry geom;
    geom.position = in_position;
    geom.normal = in_normal;
    geom.uv = in_uv;
    vec4 result = forwardPass(geom);
    out_target = result;
}
