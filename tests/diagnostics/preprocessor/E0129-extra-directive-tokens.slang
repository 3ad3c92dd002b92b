// #endif takes nothing after it (a comment is fine).
#ifdef FEATURE
#endif FEATURE
