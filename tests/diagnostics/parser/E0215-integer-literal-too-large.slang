// E0215: an integer literal that does not fit in 64 bits.
static const uint64_t kBig = 18446744073709551616;
