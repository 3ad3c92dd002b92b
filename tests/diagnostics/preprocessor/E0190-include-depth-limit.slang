// A file that includes itself stops at the include depth limit (64).
#include "E0190-include-depth-limit.slang"
