// Redefining a macro with a different body warns; the new body wins.
#define LIGHT_COUNT 4
#define LIGHT_COUNT 8
