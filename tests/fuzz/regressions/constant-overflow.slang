// Found by hand (UBSan: signed integer overflow in the checker's constant evaluation): compile-time integers
// doubling past 2^63, INT64_MIN / -1 and negating INT64_MIN. Constant arithmetic now wraps (64-bit two's
// complement), and a long `1 + 1 + ...` size is evaluated in a loop rather than recursively.
static const int c0 = 1;
static const int c1 = c0 + c0;
static const int c2 = c1 + c1;
static const int c3 = c2 + c2;
static const int c4 = c3 + c3;
static const int c5 = c4 + c4;
static const int c6 = c5 + c5;
static const int c7 = c6 + c6;
static const int c8 = c7 + c7;
static const int c9 = c8 + c8;
static const int c10 = c9 + c9;
static const int c11 = c10 + c10;
static const int c12 = c11 + c11;
static const int c13 = c12 + c12;
static const int c14 = c13 + c13;
static const int c15 = c14 + c14;
static const int c16 = c15 + c15;
static const int c17 = c16 + c16;
static const int c18 = c17 + c17;
static const int c19 = c18 + c18;
static const int c20 = c19 + c19;
static const int c21 = c20 + c20;
static const int c22 = c21 + c21;
static const int c23 = c22 + c22;
static const int c24 = c23 + c23;
static const int c25 = c24 + c24;
static const int c26 = c25 + c25;
static const int c27 = c26 + c26;
static const int c28 = c27 + c27;
static const int c29 = c28 + c28;
static const int c30 = c29 + c29;
static const int c31 = c30 + c30;
static const int c32 = c31 + c31;
static const int c33 = c32 + c32;
static const int c34 = c33 + c33;
static const int c35 = c34 + c34;
static const int c36 = c35 + c35;
static const int c37 = c36 + c36;
static const int c38 = c37 + c37;
static const int c39 = c38 + c38;
static const int c40 = c39 + c39;
static const int c41 = c40 + c40;
static const int c42 = c41 + c41;
static const int c43 = c42 + c42;
static const int c44 = c43 + c43;
static const int c45 = c44 + c44;
static const int c46 = c45 + c45;
static const int c47 = c46 + c46;
static const int c48 = c47 + c47;
static const int c49 = c48 + c48;
static const int c50 = c49 + c49;
static const int c51 = c50 + c50;
static const int c52 = c51 + c51;
static const int c53 = c52 + c52;
static const int c54 = c53 + c53;
static const int c55 = c54 + c54;
static const int c56 = c55 + c55;
static const int c57 = c56 + c56;
static const int c58 = c57 + c57;
static const int c59 = c58 + c58;
static const int c60 = c59 + c59;
static const int c61 = c60 + c60;
static const int c62 = c61 + c61;
static const int c63 = c62 + c62;
static const int c64 = c63 + c63;
static const int c65 = c64 + c64;
static const int c66 = c65 + c65;
static const int c67 = c66 + c66;
static const int c68 = c67 + c67;
static const int c69 = c68 + c68;
static const int c70 = c69 + c69;
int a[c70];
int b[(-9223372036854775807 - 1) / -1];
int c[(-9223372036854775807 - 1) % -1 + 1];
int d[-(-9223372036854775807 - 1) * 3 * 3 * 3];
int e[1 << 62 << 62];
#define S0 + 1
#define S1 S0 S0
#define S2 S1 S1
#define S3 S2 S2
#define S4 S3 S3
#define S5 S4 S4
#define S6 S5 S5
#define S7 S6 S6
#define S8 S7 S7
#define S9 S8 S8
#define S10 S9 S9
#define S11 S10 S10
#define S12 S11 S11
#define S13 S12 S12
struct A<let N : int> { int x[N]; }
A<1 S13 S13 S13 S13 S13 S13 S13 S13> y;
