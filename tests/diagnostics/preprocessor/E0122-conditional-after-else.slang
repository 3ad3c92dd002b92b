// A second #else in one conditional.
#if 1
#else
#else
#endif
