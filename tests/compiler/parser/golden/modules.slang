// Modules: the module declaration, imports (dotted, by file, legacy, re-exported), implementing and
// __include, namespaces (nested, dotted, ::), using, and access modifiers.
module scene;

import lights;
import lights.point;
import "materials/lambert.slang";
__import legacy.shading;
__exported import common.math;
implementing scene;
__include "scene-helpers.slang";
__include helpers;

namespace geometry
{
    public struct Ray { float3 origin; float3 direction; }
    internal float3 at(Ray r, float t) { return r.origin + r.direction * t; }
    private static const float kEpsilon = 1e-4;
}

namespace ns1.ns2 { int f(); }
namespace ns3::ns4 { int g() { return ns1::ns2::f() + ns1.ns2.f(); } }
namespace outer { namespace inner { } }

using ns1.ns2;
using namespace ns3::ns4;

export float3 entry() { return geometry::at(geometry::Ray(), 1.0); }
