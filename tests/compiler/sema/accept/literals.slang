// Integer literals (decimal, hex, octal, suffixes), floating literals (exponents, suffixes), booleans and
// strings, as they appear in real shader constants.
static const int kDecimal = 42;
static const int kNegative = -17;
static const uint kHexMask = 0xFF00FF00u;
static const uint kUpperHex = 0XABCDEFu;
static const int kOctal = 0755;
static const uint kUnsigned = 4294967295u;
static const int64_t kLong = 9000000000ll;
static const uint64_t kULong = 18000000000ull;
static const float kFloat = 1.5f;
static const float kNoLeading = .25;
static const float kNoTrailing = 3.;
static const float kExponent = 6.02e23;
static const float kNegExponent = 1.0e-7f;
static const half kHalf = 0.5h;
static const double kDouble = 2.718281828459045l;
static const bool kYes = true;
static const bool kNo = false;

string shaderName() { return "deferred-lighting"; }

float4 decode(uint packed) {
    float r = float((packed >> 0) & 0xFFu) / 255.0;
    float g = float((packed >> 8) & 0xFF) / 255.0;
    float b = float((packed >> 16) & 0377) / 255.0;
    float a = float(packed >> 24) * (1.0 / 255.0);
    return float4(r, g, b, a) * (kYes ? kFloat : kNoLeading) + kExponent * kNegExponent + kHalf + float(kDouble);
}

int bits() { return kDecimal + kNegative + kOctal + int(kHexMask & kUpperHex) + int(kUnsigned) + int(kLong) + int(kULong) + int(kNoTrailing); }
