// Operator overloads must take the operands their operator has (an instance operator's first is `this`).
struct V { int x; V operator+(V a, V b) { return a; } };
V operator*(V a) { return a; }
bool operator!(V a, V b) { return true; }
