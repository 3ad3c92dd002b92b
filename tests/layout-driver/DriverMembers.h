#pragma once
// What a driver says about one buffer's members, and the comparison with what layout/ reflects. Both drivers
// (GL's program interface queries, SPIR-V's decorations) are reduced to the same records, named the driver's
// way ("gShape.lights[0].position", "gShape_Buffer.data[0].x[0]"); resolveMembers maps those names to
// reflection paths and fills in the nodes a driver does not report (GL has no entry for a struct or an array of
// structs: their offset is their first member's, their stride the distance between elements).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ReflectedBuffers.h"

namespace facet::layoutdriver {

/// One member as a driver reports it.
struct DriverMember {
    std::string name;  // the driver's full name, block or instance prefix included
    int64_t offset = 0;
    int64_t arrayStride = 0;           // > 0: an array (GL names it with a trailing "[0]")
    int64_t arraySize = 0;             // elements of an array (GL: of an array of a basic type)
    bool namedByFirstElement = false;  // GL: an array of a basic type is named "x[0]" and stands for all of x
    int64_t matrixStride = 0;
    // A matrix's stored vectors, from the driver's type and storage order (GLSL mat3x2 column-major: 3 vectors
    // of 2); 0 when not a matrix. The emitter may pick either GLSL type and order for a layout, so these, not
    // the row_major flag, are what must agree with reflection.
    int64_t storedVectors = 0;
    int64_t vectorSize = 0;
    bool leaf = true;  // holds no struct: every leaf must map to a reflected path
};

/// One buffer (uniform block, storage block) as a driver reports it.
struct DriverBuffer {
    std::string name;
    int64_t dataSize = -1;       // GL_BUFFER_DATA_SIZE of a uniform block; -1 when not compared
    int64_t elementStride = -1;  // a storage buffer's top-level array stride; -1 when not reported
    std::vector<DriverMember> members;
};

/// A driver's numbers for one reflected path.
struct DriverValues {
    int64_t offset = -1;
    int64_t arrayStride = -1;
    int64_t matrixStride = -1;
    int64_t storedVectors = -1;
    int64_t vectorSize = -1;
    bool derived = false;  // computed from members (a struct or an array of structs), not reported directly
};

struct ResolvedBuffer {
    std::map<std::string, DriverValues> byPath;  // every reflected path the driver's members account for
    std::vector<std::string> unmatched;          // driver leaves that map to no reflected path
    int64_t dataSize = -1;
    int64_t elementStride = -1;
};

/// Maps the driver's members to the reflected buffer's paths.
ResolvedBuffer resolveMembers(const ReflectedBuffer& reflected, const DriverBuffer& driver);

/// One named set of driver numbers, to print beside the one under test.
struct NamedSource {
    std::string name;  // "spirv", "gl-egl"
    const ResolvedBuffer* values = nullptr;
};

/// Compares every reflected field of `reflected` with `tested`; returns one line per disagreement, each with
/// the shape, the path, the reflected number and every source's number. `compared` counts the paths checked.
std::vector<std::string> compareBuffer(const std::string& shape, const ReflectedBuffer& reflected,
                                       const NamedSource& tested, const std::vector<NamedSource>& others,
                                       size_t& compared);

}  // namespace facet::layoutdriver
