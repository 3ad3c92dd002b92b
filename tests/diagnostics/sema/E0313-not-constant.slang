// An array size that is not a compile-time integer.
float sum(float n) {
    float values[n];
    return values[0];
}
