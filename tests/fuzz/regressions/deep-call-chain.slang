// Found by hand while writing the fuzz target (checker stack overflow): a postfix chain (`()` and `.f()`) 65,536 long
// is a left-deep tree as tall, and checkExpr recursed once per level. Past 1024 levels the checker now
// reports E0206 (nested too deeply).
#define X0 ()
#define X1 X0 X0
#define X2 X1 X1
#define X3 X2 X2
#define X4 X3 X3
#define X5 X4 X4
#define X6 X5 X5
#define X7 X6 X6
#define X8 X7 X7
#define X9 X8 X8
#define X10 X9 X9
#define X11 X10 X10
#define X12 X11 X11
#define X13 X12 X12
struct S { S f() { return this; } }
void g() {}
void f() { S v; g X13 X13 X13 X13 X13 X13 X13 X13; v.f() X13 X13 X13 X13 X13 X13 X13 X13; }
