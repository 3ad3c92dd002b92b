// The expression ends after an operator.
#if 1 +
#endif
