// The #ifdef is never closed.
#ifdef USE_SHADOWS
