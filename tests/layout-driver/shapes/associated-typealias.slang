// An associated type satisfied by a typealias to a top-level struct, used as a field and as an array element.
interface IShape { associatedtype Extent; };
struct Extent3 { float3 size; };
struct Box : IShape { typealias Extent = Extent3; float volume; };
struct Holder<T : IShape> { T.Extent extents[2]; T shape; };
ParameterBlock<Holder<Box> > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.extents[0].size.x + gShape.extents[1].size.z + gShape.shape.volume;
}
