// Found by hand while writing the fuzz target (checker stack overflow): a left-associative chain of 131,072
// binary operators is a left-deep tree as tall, and checkBinary recursed once per level. The parser builds
// such chains in a loop and accepts them; the checker now walks the spine in a loop too (no diagnostic).
#define P0 + 1
#define P1 P0 P0
#define P2 P1 P1
#define P3 P2 P2
#define P4 P3 P3
#define P5 P4 P4
#define P6 P5 P5
#define P7 P6 P6
#define P8 P7 P7
#define P9 P8 P8
#define P10 P9 P9
#define P11 P10 P10
#define P12 P11 P11
#define P13 P12 P12
int sum = 1 P13 P13 P13 P13 P13 P13 P13 P13 P13 P13 P13 P13 P13 P13 P13 P13;
