#version 450 core

struct DirectionalLight {
    vec3 direction;
    vec3 color;
};

struct PointLight {
    vec3 position;
    vec3 color;
};

struct LightArray_73a4 {
    PointLight[3] lights;
};

struct LightPair_1eb8 {
    DirectionalLight head;
    LightArray_73a4 tail;
};

struct Geometry {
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

layout(std140, binding = 0) uniform gCamera_Block {
    Camera gCamera;
};

layout(std140, binding = 1) uniform lights_Block {
    LightPair_1eb8 lights;
};

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 0) out vec4 out_target;
layout(binding = 0) uniform sampler2D material_albedoMap_sampler;

Lambertian TexturedLambertian_evalPattern(Geometry g)
{
    Lambertian b;
    b.albedo = texture(material_albedoMap_sampler, g.uv).xyz;
    return b;
}

vec3 Lambertian_eval(Lambertian self, vec3 wo, vec3 wi)
{
    return self.albedo / vec3(3.1415927);
}

vec3 DirectionalLight_illuminate(DirectionalLight self, Lambertian bxdf, Geometry g, vec3 wo)
{
    return (self.color * Lambertian_eval(bxdf, wo, -self.direction)) * vec3(clamp(dot(-self.direction, g.normal), 0.0, 1.0));
}

vec3 PointLight_illuminate(PointLight self, Lambertian bxdf, Geometry g, vec3 wo)
{
    vec3 d = self.position - g.position;
    vec3 wi = normalize(d);
    return ((self.color * Lambertian_eval(bxdf, wo, wi)) * vec3(clamp(dot(wi, g.normal), 0.0, 1.0))) / vec3(dot(d, d));
}

vec3 LightArray_illuminate(LightArray_73a4 self, Lambertian bxdf, Geometry g, vec3 wo)
{
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 3; i++) {
        sum += PointLight_illuminate(self.lights[i], bxdf, g, wo);
    }
    return sum;
}

vec3 LightPair_illuminate(LightPair_1eb8 self, Lambertian bxdf, Geometry g, vec3 wo)
{
    return DirectionalLight_illuminate(self.head, bxdf, g, wo) + LightArray_illuminate(self.tail, bxdf, g, wo);
}

vec4 forwardPass(Geometry g)
{
    vec3 wo = normalize(gCamera.position - g.position);
    Lambertian pattern = TexturedLambertian_evalPattern(g);
    return vec4(LightPair_illuminate(lights, pattern, g, wo), 1.0);
}

void main()
{
    Geometry g;
    g.position = in_position;
    g.normal = in_normal;
    g.uv = in_uv;
    vec4 result = forwardPass(g);
    out_target = result;
}
