#version 450 core
layout(local_size_x = 4, local_size_y = 1, local_size_z = 1) in;
layout(std430, binding = 0) buffer gOut_Buffer {
    float data[];
} gOut;

const float[4] kWeights = float[4](1.0, 2.0, 3.0, 4.0);

void computeMain(uvec3 id)
{
    float sum = 0.0;
    for (int i = 0; i < 4; i++) {
        sum += kWeights[i] * float(id.x);
    }
    for (int j = 0; j < int(id.x); j++) {
        sum += 1.0;
    }
    gOut.data[id.x] = sum;
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    computeMain(id);
}
