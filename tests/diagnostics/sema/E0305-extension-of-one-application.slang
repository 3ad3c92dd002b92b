// `extension Box<int>` adds `twice` to Box<int> only: Box<float> has no such member.
struct Box<T> { T v; };
extension Box<int> { int twice() { return v * 2; } };
int use() {
    Box<float> b;
    return b.twice();
}
