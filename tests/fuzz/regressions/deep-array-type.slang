// Found by hand (checker stack overflow): array suffixes and `.Member` type paths 65,536 long are
// left-deep type expressions; resolveType recursed once per level, and marking the unresolved parts walked
// each subtree again at every level (quadratic). Past 1024 levels: E0206; each subtree is walked once.
#define A0 [1]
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
#define M0 .B
#define M1 M0 M0
#define M2 M1 M1
#define M3 M2 M2
#define M4 M3 M3
#define M5 M4 M4
#define M6 M5 M5
#define M7 M6 M6
#define M8 M7 M7
#define M9 M8 M8
#define M10 M9 M9
#define M11 M10 M10
#define M12 M11 M11
#define M13 M12 M12
int x A13 A13 A13 A13 A13 A13 A13 A13;
typedef int A13 A13 A13 A13 T;
namespace a { struct B {} }
a M13 M13 M13 M13 y;
