// Parameter names must be distinct.
#define BLEND(a, a) (a + a)
