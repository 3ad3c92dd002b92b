// __VA_ARGS__ belongs to variadic macros (declared with ...).
#define LOG(x) print(x, __VA_ARGS__)
