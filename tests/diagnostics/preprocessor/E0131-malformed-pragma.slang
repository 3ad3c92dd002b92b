// #pragma needs a pragma name.
#pragma 5
