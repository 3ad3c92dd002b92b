// Structs: fields, methods (reading fields unqualified and through `this`), [mutating] methods, static
// fields and methods, constructors (`__init`), nested types, and member access on values and on the type.
struct Ray {
    float3 origin;
    float3 direction;
    float tMax;

    __init(float3 o, float3 d) {
        origin = o;
        direction = normalize(d);
        tMax = 1e30;
    }

    float3 at(float t) { return origin + direction * t; }

    [mutating]
    void clip(float t) { tMax = min(tMax, t); }
};

struct Aabb {
    float3 lo;
    float3 hi;

    static const float kEpsilon = 1e-5;
    static int created;

    static Aabb empty() {
        Aabb box;
        box.lo = float3(1e30, 1e30, 1e30);
        box.hi = -box.lo;
        return box;
    }

    [mutating]
    void grow(float3 p) {
        lo = min(lo, p);
        this.hi = max(this.hi, p);
    }

    float3 extent() { return hi - lo; }

    float surfaceArea() {
        float3 e = extent();
        return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }

    // The slab test; the nested struct is the result type.
    struct Hit {
        bool hit;
        float tNear;
    };

    Hit intersect(Ray ray) {
        float3 inv = 1.0 / (ray.direction + kEpsilon);
        float3 t0 = (lo - ray.origin) * inv;
        float3 t1 = (hi - ray.origin) * inv;
        float3 tmin = min(t0, t1);
        float3 tmax = max(t0, t1);
        Hit h;
        h.tNear = max(max(tmin.x, tmin.y), tmin.z);
        float tFar = min(min(tmax.x, tmax.y), tmax.z);
        h.hit = h.tNear <= tFar && tFar >= 0 && h.tNear < ray.tMax;
        return h;
    }
};

float trace(float3 p0, float3 p1, float3 origin) {
    Aabb box = Aabb.empty();
    box.grow(p0);
    box.grow(p1);
    Ray ray = Ray(origin, p0 - origin);
    Aabb::Hit hit = box.intersect(ray);
    if (hit.hit) ray.clip(hit.tNear);
    return ray.tMax + box.surfaceArea() + Aabb::kEpsilon + length(ray.at(0.5));
}
