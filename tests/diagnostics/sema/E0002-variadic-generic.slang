// Variadic generic parameters are not supported yet: a located E0002.
struct Pack<each T> { int n; };
