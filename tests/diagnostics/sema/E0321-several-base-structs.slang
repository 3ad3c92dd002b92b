// A struct inherits from one struct at most.
struct A { int a; };
struct B { int b; };
struct C : A, B { int c; };
