// A subscript used with a number of indices that none of the type's subscripts takes.
struct Matrix3 {
    float m[9];
    __subscript(int r, int c) -> float { get { return m[r * 3 + c]; } }
};
float f(Matrix3 a) { return a[1] + a[0, 1, 2]; }
