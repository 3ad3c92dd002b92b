// In a function-like macro, '#' must be followed by a parameter.
#define NAME(x) #y
