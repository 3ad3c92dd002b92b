// `is` and `as` test the concrete type of an interface-typed (or generic) value against a type conforming to
// its interface: a target that does not conform can never match.
interface IShape { float area(); };
struct Disk : IShape { float r; float area() { return r; } };
struct Label { int id; };

bool isLabel(IShape s) { return s is Label; }
