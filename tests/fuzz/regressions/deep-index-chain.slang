// Found by hand while writing the fuzz target (checker stack overflow): a postfix chain (`[0]` and `++`) 65,536 long
// is a left-deep tree as tall, and checkExpr recursed once per level. Past 1024 levels the checker now
// reports E0206 (nested too deeply).
#define X0 [0]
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
#define Y0 ++
#define Y1 Y0 Y0
#define Y2 Y1 Y1
#define Y3 Y2 Y2
#define Y4 Y3 Y3
#define Y5 Y4 Y4
#define Y6 Y5 Y5
#define Y7 Y6 Y6
#define Y8 Y7 Y7
#define Y9 Y8 Y8
#define Y10 Y9 Y9
#define Y11 Y10 Y10
#define Y12 Y11 Y11
#define Y13 Y12 Y12
void f() { int a[4]; a X13 X13 X13 X13 X13 X13 X13 X13; a[0] Y13 Y13 Y13 Y13 Y13 Y13 Y13 Y13; }
