// `Ptr<T>` and `DescriptorHandle<T>` exist in Slang only for targets Facet does not have.
struct MyType { int a; };
uniform Ptr<MyType> pointer;
uniform DescriptorHandle<Texture2D> handle;
