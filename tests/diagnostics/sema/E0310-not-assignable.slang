// A constant cannot be assigned.
static const float kScale = 1.0;
void reset() { kScale = 2.0; }
