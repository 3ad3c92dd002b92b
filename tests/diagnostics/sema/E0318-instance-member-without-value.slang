// area() is an instance method: it needs a Square, not the type.
struct Square {
    float side;
    float area() { return side * side; }
    static float unitArea() { return 1; }
};
float f() { return Square.unitArea() + Square.area(); }
