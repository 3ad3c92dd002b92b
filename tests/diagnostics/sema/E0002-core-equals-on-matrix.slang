// IComparable's equals on a matrix value is not supported yet: a located E0002.
bool same(float2x2 a, float2x2 b) { return a.equals(b); }
