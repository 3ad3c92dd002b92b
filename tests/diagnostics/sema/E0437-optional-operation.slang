// An Optional<T> is tested with hasValue or by comparing it with `none`; comparing two Optionals (or using
// another operator on one) is refused.
interface IItem { int price(); };
struct Apple : IItem { int weight; int price() { return weight; } };

bool same(IItem a, IItem b) { return (a as Apple) == (b as Apple); }
