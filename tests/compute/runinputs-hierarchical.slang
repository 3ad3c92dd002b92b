// Slang's hierarchical input form: begin_object(type=T):name=PATH and begin_array:name=PATH open a value that
// the following lines fill (object fields by their name=, array elements in order) until `end`.
struct Inner
{
    int a;
    float b;
};

struct Params
{
    int count;
    Inner inner;
    int values[3];
};

//TEST_INPUT: begin_object(type=Params):name=gParams
//TEST_INPUT: uniform(data=[5]):name=count
//TEST_INPUT: begin_object(type=Inner):name=inner
//TEST_INPUT: set b = 1.5
//TEST_INPUT: uniform(data=[7]):name=a
//TEST_INPUT: end
//TEST_INPUT: begin_array:name=values
//TEST_INPUT: uniform(data=[10])
//TEST_INPUT: uniform(data=[20])
//TEST_INPUT: end
//TEST_INPUT: end
ParameterBlock<Params> gParams;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    outputBuffer[0] = gParams.count;
    outputBuffer[1] = gParams.inner.a;
    outputBuffer[2] = int(gParams.inner.b * 2.0);
    outputBuffer[3] = gParams.values[0];
    outputBuffer[4] = gParams.values[1];
    outputBuffer[5] = gParams.values[2];  // not given: zero
}
