#version 450

struct Camera {
    mat4 viewProj;
    vec3 position;
};

struct Layer {
    float weight;
};

struct Tuning {
    float exposure;
    float gamma;
};

struct Sky {
    float intensity;
};

struct Material {
    vec4 tint;
    Layer[2] layers;
};

layout(std140, set = 1, binding = 0) uniform gCamera_Block {
    Camera gCamera;
};

layout(std140, set = 2, binding = 0) uniform gMaterial_Block {
    Material gMaterial;
};

layout(std140, set = 3, binding = 0) uniform gMaterial_sky_Block {
    Sky gMaterial_sky;
};

layout(std140, set = 2, binding = 3) uniform gMaterial_tuning_Block {
    Tuning gMaterial_tuning;
};

layout(std140, set = 0, binding = 1) uniform gPost_Block {
    Tuning gPost;
};
layout(set = 2, binding = 1) uniform texture2D gMaterial_layers_tex[2];
layout(set = 2, binding = 2) uniform sampler gMaterial_sampler;
layout(set = 3, binding = 1) uniform textureCube gMaterial_sky_cube;
layout(set = 3, binding = 2) uniform sampler gMaterial_sky_s;

layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_worldPos;
layout(location = 0) out vec4 out_target;

vec4 Material_layered(Material self, vec2 uv)
{
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 2; ++i) {
        sum += texture(sampler2D(gMaterial_layers_tex[i], gMaterial_sampler), uv) * vec4(self.layers[i].weight);
    }
    return sum * self.tint;
}

vec4 Sky_color(Sky self, vec3 dir)
{
    return texture(samplerCube(gMaterial_sky_cube, gMaterial_sky_s), dir) * vec4(self.intensity);
}

vec4 fsMain(vec2 uv, vec3 worldPos)
{
    vec3 dir = normalize(worldPos - gCamera.position) * vec3(gCamera.viewProj[1][(gMaterial.tint.x > 0.0) ? 1 : 2]);
    vec4 c = Material_layered(gMaterial, uv) + Sky_color(gMaterial_sky, dir);
    return pow((c * vec4(gMaterial_tuning.exposure)) * vec4(gPost.exposure), vec4(1.0 / gMaterial_tuning.gamma));
}

void main()
{
    vec2 uv = in_uv;
    vec3 worldPos = in_worldPos;
    vec4 result = fsMain(uv, worldPos);
    out_target = result;
}
