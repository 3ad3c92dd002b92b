// `where S.Item : IPrice`: the shop's item type must conform to IPrice.
interface IPrice { int price(); };
interface IShop { associatedtype Item; Item sell(int n); };
struct Stone { int weight; };
struct Quarry : IShop {
    typealias Item = Stone;
    Stone sell(int n) { Stone s; s.weight = n; return s; }
};
int revenue<S : IShop>(S shop, int n) where S.Item : IPrice { return shop.sell(n).price(); }
int use() {
    Quarry q;
    return revenue(q, 3);
}
