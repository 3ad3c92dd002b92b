// A file that includes itself twice would enter 2^64 files: the number of includes entered is
// limited (10000). It also reaches the depth limit, once.
#include "E0194-include-count-limit.slang"
#include "E0194-include-count-limit.slang"
