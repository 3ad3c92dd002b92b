// break with no loop or switch around it.
float f(float x) {
    if (x > 0) break;
    return x;
}
