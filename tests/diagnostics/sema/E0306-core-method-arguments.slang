// A core interface requirement method called with arguments its declaration does not take.
int f(int a) { return a.add(1, 2) + a.neg(3); }
