// '##' needs an operand on both sides.
#define JOIN(a) ## a
