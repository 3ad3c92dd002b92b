// An #endif with no #if open.
#endif
