// Interfaces: method requirements, static method requirements, property-free inheritance between
// interfaces (a type conforming to the derived one must meet both), several conformances on one struct, a
// generic interface, and generic code calling requirements through bounds.
interface IShape {
    float area();
    float3 centroid();
};

interface IBounded : IShape {
    float3 boundsMin();
    float3 boundsMax();
};

interface IFactory {
    static This unit();  // a static requirement: called on the type
};

interface ISampler<T> {
    T sample(float2 uv);
};

struct Sphere : IBounded, IFactory {
    float3 center;
    float radius;

    float area() { return 4.0 * 3.14159265 * radius * radius; }
    float3 centroid() { return center; }
    float3 boundsMin() { return center - radius; }
    float3 boundsMax() { return center + radius; }
    static Sphere unit() {
        Sphere s;
        s.center = 0;
        s.radius = 1;
        return s;
    }
};

struct Box : IBounded {
    float3 lo, hi;
    float area() {
        float3 e = hi - lo;
        return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
    float3 centroid() { return (lo + hi) * 0.5; }
    float3 boundsMin() { return lo; }
    float3 boundsMax() { return hi; }
};

struct Checker : ISampler<float3> {
    float3 a, b;
    float3 sample(float2 uv) { return (int(floor(uv.x * 8)) + int(floor(uv.y * 8))) % 2 == 0 ? a : b; }
};

float3 extent<S : IBounded>(S shape) { return shape.boundsMax() - shape.boundsMin(); }

float density<S : IShape>(S shape, float mass) { return mass / max(shape.area(), 1e-6); }

T makeUnit<T : IFactory>() { return T.unit(); }

float3 average<S : ISampler<float3> >(S s) { return (s.sample(float2(0, 0)) + s.sample(float2(0.5, 0.5))) * 0.5; }

float3 use(Box box, Checker c) {
    Sphere s = makeUnit<Sphere>();
    return extent(s) + extent(box) + density(box, 2.0) + density(s, 1.0) + average(c);
}
