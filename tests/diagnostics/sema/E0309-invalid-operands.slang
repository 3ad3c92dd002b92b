// Bit operators need integers.
float mask(float a, float b) { return a & b; }
