// #include needs "file" or <file>.
#include lights.slang
