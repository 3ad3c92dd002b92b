// A variable called like a function.
float shade(float k) {
    float scale = 2.0;
    return scale(k);
}
