#include "ModuleGenerator.h"

#include <algorithm>

namespace facet::bench {

namespace {

// One unit; "@" stands for the unit number. Every name is unit-local, so units never collide and lookup
// tables grow with the module as they would in a real shader library.
constexpr const char* kUnit = R"(// unit @
interface IValue@ {
    float3 value();
};

interface IShade@ {
    associatedtype Out : IValue@;
    Out shade(float3 n, float3 l);
    static float weight();
};

struct Value@ : IValue@ {
    float3 c;
    float3 value() { return c; }
};

struct Diffuse@ : IShade@ {
    float3 albedo;
    float roughness;
    typedef Value@ Out;
    Value@ shade(float3 n, float3 l) {
        Value@ v;
        v.c = albedo * saturate(dot(n, l)) * (1.0 - 0.5 * roughness);
        return v;
    }
    static float weight() { return 0.5; }
};

struct Glossy@ : IShade@ {
    float3 specular;
    float power;
    typealias Out = Value@;
    Value@ shade(float3 n, float3 l) {
        float3 h = normalize(n + l);
        Value@ v;
        v.c = specular * pow(max(dot(n, h), 0.0), power);
        return v;
    }
    static float weight() { return 0.25; }
};

struct Stack@<S : IShade@, let N : int> {
    S layers[N];
    float3 eval(float3 n, float3 l) {
        float3 sum = float3(0.0, 0.0, 0.0);
        for (int k = 0; k < N; ++k)
            sum += layers[k].shade(n, l).value() * S.weight();
        return sum;
    }
};

float3 blend@<A : IShade@, B : IShade@>(A a, B b, float t, float3 n, float3 l) {
    return lerp(a.shade(n, l).value(), b.shade(n, l).value(), t);
}

struct Plain@ {
    float4 data;
    float4x4 transform;
};

extension Plain@ : IValue@ {
    float3 value() { return mul(transform, data).xyz; }
};

float4 use@(float3 n, float3 l, int count) {
    Diffuse@ d;
    d.albedo = float3(0.5, 0.5, 0.5);
    d.roughness = 0.25;
    Glossy@ g;
    g.specular = float3(1.0, 1.0, 1.0);
    g.power = 32.0;
    float3 c = blend@(d, g, 0.5, normalize(n), normalize(l));
    Stack@<Diffuse@, 4> stack;
    for (int k = 0; k < 4; k++) stack.layers[k] = d;
    c += stack.eval(n, l);
    if (count > 2) {
        c *= 0.5;
    } else {
        c = max(c, float3(0.1, 0.1, 0.1));
    }
    switch (count) {
    case 0: c.x = 1.0; break;
    case 1: c.y = clamp(c.y, 0.0, 1.0); break;
    default: break;
    }
    Plain@ p;
    p.data = float4(c, 1.0);
    return float4(p.value() + c, 1.0);
}

)";
// Function and method bodies per unit: value, shade x2, weight x2, eval, blend, value (extension), use.
constexpr size_t kFunctionsPerUnit = 9;

}  // namespace

GeneratedModule generateModule(size_t minLines) {
    const std::string unit = kUnit;
    const size_t unitLines = static_cast<size_t>(std::count(unit.begin(), unit.end(), '\n'));
    GeneratedModule module;
    for (size_t index = 0; module.lines < minLines; ++index) {
        const std::string number = std::to_string(index);
        for (char ch : unit) {
            if (ch == '@')
                module.text += number;
            else
                module.text += ch;
        }
        module.lines += unitLines;
        module.functions += kFunctionsPerUnit;
    }
    return module;
}

}  // namespace facet::bench
