// MAX takes two arguments.
#define MAX(a, b) ((a) > (b) ? (a) : (b))
MAX(1, 2, 3)
