// A macro name must be an identifier.
#define 42 answer
