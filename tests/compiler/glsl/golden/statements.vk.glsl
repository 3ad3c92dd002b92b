#version 450
layout(local_size_x = 2, local_size_y = 1, local_size_z = 1) in;

struct Ray {
    vec3 origin;
    vec3 direction;
};

layout(std140, set = 0, binding = 1) uniform Frame {
    layout(offset = 0) mat4 viewProj;
    layout(offset = 64) float time;
};
layout(std430, set = 0, binding = 2) buffer results_Buffer {
    vec4 data[];
} results;

const int[3] kWeights = int[3](1, 2, 3);
const float kScale = 2.5;

int facet_srem(int a, int b) { return sign(a) * (abs(a) % abs(b)); }

Ray Ray_init(vec3 o, vec3 d)
{
    Ray self = Ray(vec3(0.0), vec3(0.0));
    {
        self.origin = o;
        self.direction = normalize(d);
    }
    return self;
}

vec3 Ray_at(Ray self, float t)
{
    return self.origin + (self.direction * vec3(t));
}

void split(vec3 v, out float len, inout vec3 dir)
{
    len = length(v);
    dir = v / vec3(len);
}

float weighted(float x, float w)
{
    return x * w;
}

vec4 shade(vec3 n, int count, int mode)
{
    Ray r = Ray_init(vec3(0.0, 0.0, 0.0), n);
    vec3 p = Ray_at(r, time);
    float len;
    vec3 dir = vec3(1.0);
    split(p, len, dir);
    float acc = 0.0;
    for (int i = 0; i < count; ++i) {
        if (i == 2) {
            continue;
        }
        acc += weighted(float(i), 0.5) * float(kWeights[facet_srem(i, 3)]);
    }
    int k = 0;
    while (k < 4) {
        k += 1;
        if (acc > 10.0) {
            break;
        }
    }
    do {
        acc -= 1.0;
    } while (acc > 100.0);
    switch (int(mode)) {
        case 0:
            acc = 0.0;
            break;
        case 3:
            acc *= kScale;
            break;
        default:
            break;
    }
    vec2 uv = vec2(p.x, p.y);
    uint bits = (count > 0) ? 1u : 0u;
    return vec4(dir.zyx * vec3(acc), uv.x + float(bits));
}

void csMain(uvec3 id)
{
    results.data[id.x] = shade(vec3(1.0, 0.0, 0.0), int(id.x) + 3, (id.x == 0u) ? 3 : 4);
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    csMain(id);
}
