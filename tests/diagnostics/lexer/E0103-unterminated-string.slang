#define GREETING "hello, world
static const float x = 1.0;
