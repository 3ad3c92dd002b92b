// Not a crasher: exercises the fuzz target's virtual files (#include, import, //@file) so the regression
// run covers them.
#include "common.slang"
#include <defs.h>
import shapes;
import lib.math;
import extra;
float4 main(float3 p) : SV_Target {
    Circle c; c.radius = FUZZ_COUNT;
    return float4(commonScale(p) * c.area() * extraValue(), STR(x)[0]);
}
//@file extra.slang
#include "main.slang"
float extraValue() { return FUZZ_FN(1); }
