//REFLECT-ENTRY: computeMain compute
//REFLECT-NO-CODEGEN: yes
// The same kind of program laid out without specialization arguments: each interface-typed global is an
// existential slot (slangc's existentialTypeParam / existentialObjectParam, numbered in specialization order)
// with its interface, and "specializationParameters" lists them (none has an argument); the ordinary
// parameters are laid out as they will be once it is specialized.
interface IMaterial { float3 shade(float3 n); }
interface ILight { float power(); }

IMaterial gMaterial;
uniform float gExposure;
ParameterBlock<ILight> gLight;
RWStructuredBuffer<float4> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uniform ILight fill) {
    float3 c = gMaterial.shade(float3(0, 1, 0));
    outputBuffer[0] = float4(c * gExposure * gLight.power() * fill.power(), 1);
}
