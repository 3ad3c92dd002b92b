// `where T.Value == int` holds for IntBox, not for FloatBox.
interface IBox { associatedtype Value; Value get(); };
struct IntBox : IBox { typealias Value = int; int get() { return 1; } };
struct FloatBox : IBox { typealias Value = float; float get() { return 1.0; } };
int unbox<T>(T box) where T : IBox where T.Value == int { return box.get(); }
int use() {
    IntBox a;
    FloatBox b;
    return unbox(a) + unbox<FloatBox>(b);
}
