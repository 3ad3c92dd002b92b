// A property or subscript without a `set` accessor cannot be assigned.
struct Circle {
    float r;
    property float area { get { return 3.0 * r * r; } }
    __subscript(int i) -> float { get { return r * i; } }
};
void grow(inout Circle c) {
    c.area = 12.0;
    c[2] += 1.0;
}
