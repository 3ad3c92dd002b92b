// Structs, interfaces, builtin scalars, vectors and matrices, and a blanket extension's own parameter can be
// extended; an array type cannot.
interface IScaled { float scale(); };
extension float[4] : IScaled { float scale() { return 1.0; } };
