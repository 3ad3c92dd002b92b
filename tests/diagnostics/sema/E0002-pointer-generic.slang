// `Ptr<T>`, `DescriptorHandle<T>` and its short form `T.Handle` exist in Slang only for targets Facet lacks.
struct MyType { int a; };
uniform Ptr<MyType> pointer;
uniform DescriptorHandle<Texture2D> handle;
uniform StructuredBuffer<float4>.Handle shortHand;
