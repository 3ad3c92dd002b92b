// A value whose type is a generic parameter cannot be stored in an interface-typed value: its bits are not
// known where the value is boxed (make the slot generic too).
interface IShape { float area(); };
struct Disk : IShape { float r; float area() { return 3.0 * r * r; } };

float areaOf(IShape s) { return s.area(); }
float twice<T : IShape>(T value) { return areaOf(value) * 2.0; }
float use() { Disk d; d.r = 1.0; return twice(d); }
