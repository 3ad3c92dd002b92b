// entry vs
#version 450 core
#extension GL_ARB_shader_draw_parameters : require

layout(location = 0) in vec3 in_p;
layout(location = 0) out vec2 out_uv;
layout(location = 1) flat out int out_layer;

void vs(vec3 p, uint vid, out vec4 pos, out vec2 uv, out int layer)
{
    pos = vec4(p, 1.0);
    uv = p.xy;
    layer = int(vid % 3u);
}

void main()
{
    vec3 p = in_p;
    uint vid = uint(gl_VertexID - gl_BaseVertexARB);
    vec4 pos;
    vec2 uv;
    int layer;
    vs(p, vid, pos, uv, layer);
    gl_Position = pos;
    out_uv = uv;
    out_layer = layer;
}
// entry fs
#version 450 core

struct Layer {
    float weight;
};

struct Terrain {
    Layer[3] layers;
};

layout(std140, binding = 0) uniform gTerrain_Block {
    Terrain gTerrain;
};

layout(location = 0) in vec2 in_uv;
layout(location = 1) flat in int in_layer;
layout(location = 0) out vec4 out_target;
layout(binding = 0) uniform sampler2D gTerrain_layers_tex_s[3];
layout(binding = 3) uniform sampler2D gTerrain_detail_detailSampler[2];

vec4 Layer_sample(Layer self, vec2 uv, int this_index)
{
    return texture(gTerrain_layers_tex_s[this_index], uv) * vec4(self.weight);
}

vec4 fs(vec4 pos, vec2 uv, int layer, out float depth)
{
    vec4 c = Layer_sample(gTerrain.layers[layer], uv, layer);
    c += texture(gTerrain_detail_detailSampler[1], uv);
    c += texture(gTerrain_detail_detailSampler[layer & 1], uv);
    depth = pos.z;
    return c;
}

void main()
{
    vec4 pos = gl_FragCoord;
    vec2 uv = in_uv;
    int layer = in_layer;
    float depth;
    vec4 result = fs(pos, uv, layer, depth);
    gl_FragDepth = depth;
    out_target = result;
}
