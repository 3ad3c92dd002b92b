// The invocation's ')' never comes.
#define SQUARE(x) ((x) * (x))
SQUARE((1 + 2)
