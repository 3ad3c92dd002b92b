#include "DriverMembers.h"

#include <set>

#include "facet/compiler/sema/Type.h"

namespace facet::layoutdriver {

using compiler::layout::LayoutKind;
using compiler::layout::MatrixLayout;
using compiler::layout::UniformField;

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The reflected path a driver name stands for: the longest tail of the name, cut at a '.', that is a
/// reflected path. The cut removes the block's name, the instance or wrapper member ("gShape.") and a storage
/// buffer's runtime array ("gShape_Buffer.data[0]."), whatever the emitter called them.
std::string pathOf(const std::string& name, const std::set<std::string>& paths) {
    if (paths.count(name)) return name;
    for (size_t dot = name.find('.'); dot != std::string::npos; dot = name.find('.', dot + 1)) {
        std::string tail = name.substr(dot + 1);
        if (paths.count(tail)) return tail;
    }
    return {};
}

/// The offset of a node GL does not report (a struct, an array of structs): its lowest member's.
int64_t lowestOffsetUnder(const std::string& path, const std::map<std::string, DriverValues>& direct) {
    if (auto it = direct.find(path); it != direct.end()) return it->second.offset;
    int64_t lowest = -1;
    for (auto it = direct.lower_bound(path); it != direct.end(); ++it) {
        const std::string& key = it->first;
        if (key.compare(0, path.size(), path) != 0) break;  // keys under `path` sort right after it
        if (key.size() == path.size() || (key[path.size()] != '.' && key[path.size()] != '[')) continue;
        if (lowest < 0 || it->second.offset < lowest) lowest = it->second.offset;
    }
    return lowest;
}

/// Such a node's numbers: its offset, and for an array the distance between its first two elements.
bool derive(const UniformField& field, const std::map<std::string, DriverValues>& direct, DriverValues& out) {
    out.offset = lowestOffsetUnder(field.path, direct);
    if (out.offset < 0) return false;
    out.derived = true;
    if (field.kind == LayoutKind::Array && field.arrayCount >= 2) {
        const int64_t first = lowestOffsetUnder(field.path + "[0]", direct);
        const int64_t second = lowestOffsetUnder(field.path + "[1]", direct);
        if (first >= 0 && second >= 0) out.arrayStride = second - first;
    }
    return true;
}

}  // namespace

ResolvedBuffer resolveMembers(const ReflectedBuffer& reflected, const DriverBuffer& driver) {
    std::set<std::string> paths;
    for (const UniformField& f : reflected.fields) paths.insert(f.path);

    ResolvedBuffer out;
    out.dataSize = driver.dataSize;
    out.elementStride = driver.elementStride;
    std::map<std::string, DriverValues> direct;
    for (const DriverMember& m : driver.members) {
        // GL names an array of a basic type by its first element ("x[0]") and reports the whole array there.
        std::string name = m.name;
        if (m.namedByFirstElement && endsWith(name, "[0]")) name.resize(name.size() - 3);
        const std::string path = pathOf(name, paths);
        if (path.empty()) {
            if (m.leaf) out.unmatched.push_back(m.name);
            continue;
        }
        direct[path] = {m.offset,
                        m.arrayStride > 0 ? m.arrayStride : -1,
                        m.matrixStride > 0 ? m.matrixStride : -1,
                        m.storedVectors,
                        m.vectorSize,
                        false};
        // Elements of an array GL reports as one entry (SPIR-V members list their elements themselves).
        for (int64_t k = 0; m.arrayStride > 0 && k < m.arraySize; ++k) {
            const std::string element = path + "[" + std::to_string(k) + "]";
            if (paths.count(element) && !direct.count(element))
                direct[element] = {m.offset + k * m.arrayStride,
                                   -1,
                                   m.matrixStride > 0 ? m.matrixStride : -1,
                                   m.storedVectors,
                                   m.vectorSize,
                                   false};
        }
    }
    out.byPath = direct;
    for (const UniformField& f : reflected.fields) {
        if (direct.count(f.path)) continue;
        DriverValues v;
        if (derive(f, direct, v)) out.byPath[f.path] = v;
    }
    return out;
}

namespace {

std::string number(int64_t v) { return v < 0 ? std::string("n/a") : std::to_string(v); }
std::string offsetOf(const DriverValues& v) { return number(v.offset); }
std::string arrayStrideOf(const DriverValues& v) { return number(v.arrayStride); }
std::string matrixStrideOf(const DriverValues& v) { return number(v.matrixStride); }
std::string storedVectorsOf(const DriverValues& v) { return number(v.storedVectors) + " x " + number(v.vectorSize); }

/// "shape S, buffer, path 'p', offset: reflected 16, gl-egl 32 (derived), spirv 16"
std::string line(const std::string& shape, const std::string& label, const std::string& path, const char* what,
                 const std::string& expected, const NamedSource& tested, const std::vector<NamedSource>& others,
                 std::string (*show)(const DriverValues&)) {
    auto valueIn = [&](const NamedSource& s) {
        auto it = s.values->byPath.find(path);
        if (it == s.values->byPath.end()) return std::string("missing");
        return show(it->second) + (it->second.derived ? " (derived)" : "");
    };
    std::string out = "shape " + shape + ", " + label + ", path '" + path + "', " + what + ": reflected " + expected +
                      ", " + tested.name + " " + valueIn(tested);
    for (const NamedSource& o : others)
        if (o.values) out += ", " + o.name + " " + valueIn(o);
    return out;
}

/// The vectors a matrix field stores by reflection: rows of C components when row-major, columns of R when
/// column-major (docs/layout.md).
std::pair<int64_t, int64_t> storedVectors(const UniformField& f) {
    const int64_t rows = f.type ? f.type->rows : 0, cols = f.type ? f.type->cols : 0;
    return f.matrixLayout == MatrixLayout::RowMajor ? std::pair{rows, cols} : std::pair{cols, rows};
}

}  // namespace

std::vector<std::string> compareBuffer(const std::string& shape, const ReflectedBuffer& reflected,
                                       const NamedSource& tested, const std::vector<NamedSource>& others,
                                       size_t& compared) {
    std::vector<std::string> problems;
    const ResolvedBuffer& got = *tested.values;
    for (const std::string& name : got.unmatched)
        problems.push_back("shape " + shape + ", " + reflected.label + ": " + tested.name + " reports member '" + name +
                           "' that reflection has no path for");
    for (const UniformField& f : reflected.fields) {
        ++compared;
        auto report = [&](const char* what, const std::string& expected, std::string (*show)(const DriverValues&),
                          const std::string& note = {}) {
            problems.push_back(line(shape, reflected.label, f.path, what, expected, tested, others, show) + note);
        };
        auto it = got.byPath.find(f.path);
        if (it == got.byPath.end()) {
            report("offset", std::to_string(f.offset), offsetOf, " (the driver has no member for this path)");
            continue;
        }
        const DriverValues& v = it->second;
        if (v.offset != f.offset) report("offset", std::to_string(f.offset), offsetOf);
        if (f.kind == LayoutKind::Array && v.arrayStride >= 0 && v.arrayStride != f.arrayStride)
            report("array stride", std::to_string(f.arrayStride), arrayStrideOf);
        if (f.kind == LayoutKind::Array && v.arrayStride < 0 && f.arrayCount >= 2)
            report("array stride", std::to_string(f.arrayStride), arrayStrideOf, " (no stride from the driver)");
        if (f.kind == LayoutKind::Matrix && v.matrixStride != f.matrixStride)
            report("matrix stride", std::to_string(f.matrixStride), matrixStrideOf);
        const auto [vectors, size] = storedVectors(f);
        if (f.kind == LayoutKind::Matrix && (v.storedVectors != vectors || v.vectorSize != size))
            report("stored vectors", std::to_string(vectors) + " x " + std::to_string(size), storedVectorsOf);
    }
    // A block's uniformSize is its struct's size rounded up to the struct's alignment (docs/layout.md), so a
    // buffer that large is always enough; a driver may round the block only to 16 (Mesa does with a dvec3
    // inside: 112 where reflection says 128). Too small would be a bug; more than the rounding would be too.
    if (reflected.kind == BufferKind::Uniform && got.dataSize >= 0 &&
        (got.dataSize > reflected.size ||
         int64_t(reflected.size) > int64_t(compiler::layout::alignUp(uint32_t(got.dataSize), reflected.alignment))))
        problems.push_back("shape " + shape + ", " + reflected.label + ": buffer size reflected " +
                           std::to_string(reflected.size) + " (alignment " + std::to_string(reflected.alignment) +
                           "), " + tested.name + " " + std::to_string(got.dataSize));
    if (reflected.kind == BufferKind::Storage && got.elementStride >= 0 && got.elementStride != reflected.size)
        problems.push_back("shape " + shape + ", " + reflected.label + ": element stride reflected " +
                           std::to_string(reflected.size) + ", " + tested.name + " " +
                           std::to_string(got.elementStride));
    return problems;
}

}  // namespace facet::layoutdriver
