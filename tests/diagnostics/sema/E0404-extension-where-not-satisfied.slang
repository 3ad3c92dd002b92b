// `extension<T> Box<T> : IShow where T : IShow` makes Box<T> show only when T does: Box<int> does not.
interface IShow { int show(); };
struct Box<T> { T inner; };
extension<T> Box<T> : IShow where T : IShow { int show() { return inner.show(); } };
int display<S : IShow>(S s) { return s.show(); }
int use() {
    Box<int> b;
    return display(b);
}
