#pragma once
// The ray-tracing declarations of Slang's core module (RayDesc, RaytracingAccelerationStructure's users,
// RayQuery, TraceRay, ReportHit, the RAY_FLAG_* constants ...), written in the language as a module of their
// own. No target here has ray tracing, so the point is that modules mentioning them check: a module whose
// text names one of them imports this module implicitly (behind its own names), and the GLSL emitter refuses
// any call of its functions that code generation reaches with a located E0002 (they carry the attribute
// kRayTracingAttribute). Modules that never name them never load it, so checking costs what it did.
#include <string_view>

namespace facet::compiler::sema {

/// The name the checker asks its module loader for; not a name a source can import.
constexpr std::string_view kRayTracingModuleName = "<facet ray tracing>";
/// The attribute on each of its functions and methods: a call of one cannot be translated on these targets.
constexpr std::string_view kRayTracingAttribute = "__facetRayTracing";

/// The module's text.
std::string_view rayTracingModuleSource();
/// Whether a source text names something the module declares (a word, not inside another identifier).
bool mentionsRayTracing(std::string_view text);

}  // namespace facet::compiler::sema
