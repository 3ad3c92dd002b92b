// The shader library's Camera and DrawTransform blocks (shaderlib/scene/frame.slang), as the blocks design binds
// them: the renderer writes them by path and the C++ mirrors (facet/shaderlib/ShaderLibrary.h) by memcpy.
import frame;
ParameterBlock<Camera> gShape;
ParameterBlock<DrawTransform> gDraw;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.viewProj[1][2] + gShape.position.y + gShape.exposure + gDraw.world[3][0] +
                 gDraw.normalMatrix[2][1];
}
