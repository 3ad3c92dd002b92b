// Conveniences of Slang's chapter 3 that Facet does not provide yet: tuples, Conditional fields, error handling.
enum MyError { Failure };
int mayFail(int x) throws MyError { return x; }

struct Vertex<bool hasNormal>
{
    float3 position;
    Conditional<float3, hasNormal> normal;
};

int useTuples()
{
    Tuple<int, float> t = makeTuple(1, 2.0f);
    return 0;
}
