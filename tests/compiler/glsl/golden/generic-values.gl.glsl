#version 450 core
layout(local_size_x = 8, local_size_y = 1, local_size_z = 1) in;

struct Window_ddac {
    float[8] weights;
};
layout(std430, binding = 0) buffer results_Buffer {
    float data[];
} results;

float Window_apply(Window_ddac self, float x)
{
    float sum = 0.0;
    for (int i = 0; i < 8; ++i) {
        sum += self.weights[i] * x;
    }
    return sum;
}

void csMain(uvec3 id)
{
    Window_ddac w;
    for (int i = 0; i < 8; ++i) {
        w.weights[i] = 1.0 / 8.0;
    }
    results.data[id.x] = Window_apply(w, float(id.x));
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    csMain(id);
}
