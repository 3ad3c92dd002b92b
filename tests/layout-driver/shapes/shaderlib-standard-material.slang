// The plain data of the shader library's StandardMaterialT (shaderlib/materials/standard_material.slang):
// glTF's factors, as one material block holds them beside its textures.
import standard_material;
ParameterBlock<StandardMaterialT<31> > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.baseColorFactor.w + gShape.metallicFactor + gShape.roughnessFactor +
                 gShape.emissiveFactor.y + gShape.normalScale + gShape.occlusionStrength;
}
