// Pointer types `T*` and `->` exist in Slang only for SPIR-V, C++ and CUDA.
struct MyType { int a; };
int first(MyType* p)
{
    return p->a;
}
