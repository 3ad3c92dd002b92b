// reinterpret<T>(value) needs a target no smaller than the value, 32-bit int/uint/float leaves, and a value
// that can be read more than once (no calls).
struct Big { float4 a; uint b; };
struct Flag { bool on; };
struct Half2 { half x; half y; };
Big makeBig() { Big b; b.a = float4(0.0); b.b = 0; return b; }

uint4 tooSmall(Big b) { return reinterpret<uint4>(b); }
uint boolLeaf(Flag f) { return reinterpret<uint>(f); }
uint halfLeaves(Half2 h) { return reinterpret<uint>(h); }
uint4 computed() { return reinterpret<uint4>(makeBig().a); }
uint4 twoValues(uint a, uint b) { return reinterpret<uint4>(a, b); }
