// half is 2 bytes: on Vulkan through GL_EXT_shader_explicit_arithmetic_types (compared with the SPIR-V
// decorations); OpenGL 4.5 core has no 16-bit floats, so the GL target refuses it.
//LAYOUT-DRIVER-UNSUPPORTED-GL: the type 'half' is not available on the GL target
struct S { half a; float b; half c; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = float(gShape.a) + gShape.b + float(gShape.c); }
