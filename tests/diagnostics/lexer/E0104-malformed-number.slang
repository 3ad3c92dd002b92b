static const int a = 12abc;
static const float b = 1e+;
