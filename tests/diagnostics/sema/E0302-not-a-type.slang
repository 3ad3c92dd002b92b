// A variable's name used where a type is required.
static const float scale = 2.0;
scale makeScaled(float x) { return x; }
