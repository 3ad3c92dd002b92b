// A property with only a `set` accessor can be assigned but not read.
struct Sink {
    int total;
    property int input { set { total += newValue; } }
};
int f(Sink s) {
    s.input = 3;
    s.input += 1;
    return s.input;
}
