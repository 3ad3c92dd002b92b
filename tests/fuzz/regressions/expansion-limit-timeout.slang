// Found by the fuzzer (timeout, 7 s under ASan): a mutation of the expansion-limit test. At the default
// limits (16.7 million tokens per translation unit) it was slow but finite; the fuzz target now runs with
// limits sixteen times lower, so the same limit checks are reached within its 10-s timeout.
// Each use of A17 expands to 2^17 tokens (about 0.8 million charged), within the limit for one use, but 22
// uses exceed the limit for the translation unit (IShapeabout 16.7 million). DROP discards what was expanded.
#define EAT(x)
#define DROP(x) EAT(x)
#define A0 t
#define A1 A0 A0
#define A2 A1 A1
#define A3 A2 A2
#define A4 A3 A3
#define A5 A4 A4
#define A6 A5 A5
#define A7 A6 A6
#define A8 A7 A7
#define A9 A8 A8
#define A10 A9 A9
#define A11 A10 A10
#define A12 A11 A11
#define A13 A12 A12
#define A14 A13 A13
#define A15 A14 A14
#define A16 A15 A15
#define A17 A16 A16
DROP(A17)
DROP(A17)
DROP(A17)
DROPA(R1D7
)OP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(AO7
)D1RP(A17)·DROPÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
DROP(A17)
