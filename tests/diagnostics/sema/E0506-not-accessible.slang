// access_lib's internal declarations are not visible outside it (no modifier in such a module is internal too).
import access_lib;

float f(Surface s) {
    float a = scalePublic(s.albedo);
    return a + scaleInternal(1) + s.cached;
}
