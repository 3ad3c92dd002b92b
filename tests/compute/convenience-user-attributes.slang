// User-defined attributes: `[__AttributeUsage(...)] struct NameAttribute { fields }` declares `[Name(args)]`,
// written on variables, fields, functions, structs and parameters; code generation ignores them.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[__AttributeUsage(_AttributeTargets.Var)]
struct MaxValueAttribute
{
    int value;
    string description;
};

[__AttributeUsage(_AttributeTargets.Function | _AttributeTargets.Struct)]
struct RoleAttribute { string name; };

[__AttributeUsage(_AttributeTargets.Param)]
struct RangeAttribute { float lo; float hi; };

[__AttributeUsage(_AttributeTargets.Var)]
struct ColorAttribute {};

[Role("data")]
struct Sample
{
    [MaxValue(12, "the scale factor")]
    int scale;
    [Color]
    float tint;
};

static const int kLimit = 4;

[Role("scaled")]
int scaled([Range(0.0, 1.0)] float weight, [MaxValue(kLimit * 2, "count")] int count)
{
    return int(weight * 4.0) + count;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    [MaxValue(3, "local")] int local = 3;
    Sample s;
    s.scale = 12;
    s.tint = 0.5;
    outputBuffer[0] = s.scale;
    outputBuffer[1] = int(s.tint * 10.0);
    outputBuffer[2] = scaled(0.5, 5);
    outputBuffer[3] = local * scaled(1.0, 1);
}
