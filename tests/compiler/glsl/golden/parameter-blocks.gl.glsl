#version 450 core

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

layout(std140, binding = 1) uniform gCamera_Block {
    Camera gCamera;
};

layout(std140, binding = 2) uniform gMaterial_Block {
    Material gMaterial;
};

layout(std140, binding = 4) uniform gMaterial_sky_Block {
    Sky gMaterial_sky;
};

layout(std140, binding = 3) uniform gMaterial_tuning_Block {
    Tuning gMaterial_tuning;
};

layout(std140, binding = 0) uniform gPost_Block {
    Tuning gPost;
};

layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_worldPos;
layout(location = 0) out vec4 out_target;
layout(binding = 0) uniform sampler2D gMaterial_layers_tex_sampler[2];
layout(binding = 2) uniform samplerCube gMaterial_sky_cube_s;

vec4 Material_layered(Material self, vec2 uv)
{
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 2; ++i) {
        sum += texture(gMaterial_layers_tex_sampler[i], uv) * vec4(self.layers[i].weight);
    }
    return sum * self.tint;
}

vec4 Sky_color(Sky self, vec3 dir)
{
    return texture(gMaterial_sky_cube_s, dir) * vec4(self.intensity);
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
