// Signed 64-bit overflow wraps, with a warning.
#if 9223372036854775807 + 1 < 0
#endif
