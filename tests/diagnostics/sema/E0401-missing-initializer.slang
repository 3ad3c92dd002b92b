// An `__init(int, int)` requirement: Point has no constructor with those parameters.
interface IPair { __init(int a, int b); };
struct Point : IPair {
    int x, y;
    __init(int a) { x = a; y = a; }
};
