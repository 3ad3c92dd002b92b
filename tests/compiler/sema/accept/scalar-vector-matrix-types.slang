// Every scalar type, vectors and matrices in their short (`float3`, `half4x4`) and generic
// (`vector<T, N>`, `matrix<T, R, C>`) spellings, and their construction from mixed parts.
bool b = true;
int i = -3;
uint u = 7u;
int64_t big = 1;
uint64_t ubig = 2;
half h = 0.5h;
float f = 1.0f;
double dbl = 2.0l;
dword dw = 4;
min16float lowp = 0.25;

float3 position = float3(1, 2, 3);
int2 texel = int2(4, 5);
uint4 mask = uint4(1, 2, 3, 4);
bool3 flags = bool3(true, false, true);
half2 packedUv = half2(0.5, 0.5);
double4 precise = double4(1, 2, 3, 4);

vector<float, 3> generic3 = float3(0, 1, 0);
vector<int, 2> generic2 = int2(1, 2);
matrix<float, 3, 3> rotation = float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1);
float4x4 world;
half3x3 tangentFrame;
float2x4 wide;

float4 construct(float3 rgb, float2 xy) {
    float4 a = float4(rgb, 1.0);         // vector + scalar
    float4 c = float4(xy, xy);           // two vectors
    float4 d = float4(xy.x, rgb.yz, 0);  // scalar, vector, scalar
    float4 splat = 0.5;                  // a scalar splats
    float3 truncated = (float3)a;        // an explicit cast truncates
    float3x3 m = float3x3(rgb, rgb.yzx, rgb.zxy);  // rows from vectors
    float3 row = m[1];
    float element = m[2][0];
    return a + c + d + splat + float4(truncated + row, element);
}

uint packColor(float4 c) {
    uint4 bytes = uint4(saturate(c) * 255.0);
    return bytes.x | (bytes.y << 8) | (bytes.z << 16) | (bytes.w << 24);
}
