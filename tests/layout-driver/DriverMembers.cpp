#include "DriverMembers.h"

#include <algorithm>
#include <set>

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

/// A node GL does not report: offset of its first member, stride between its first two elements.
bool derive(const UniformField& field, const std::map<std::string, DriverValues>& direct, DriverValues& out) {
    int64_t lowest = -1;
    for (auto it = direct.lower_bound(field.path); it != direct.end(); ++it) {
        const std::string& key = it->first;
        if (key.compare(0, field.path.size(), field.path) != 0) break;
        if (key.size() == field.path.size() || (key[field.path.size()] != '.' && key[field.path.size()] != '['))
            continue;
        if (lowest < 0 || it->second.offset < lowest) lowest = it->second.offset;
    }
    if (lowest < 0) return false;
    out.offset = lowest;
    out.derived = true;
    if (field.kind == LayoutKind::Array && field.arrayCount >= 2) {
        DriverValues first, second;
        UniformField e0 = field, e1 = field;
        e0.path = field.path + "[0]";
        e1.path = field.path + "[1]";
        e0.kind = e1.kind = LayoutKind::Struct;  // only the offsets matter here
        auto find = [&](const UniformField& e, DriverValues& v) {
            auto d = direct.find(e.path);
            if (d != direct.end()) return v = d->second, true;
            return derive(e, direct, v);
        };
        if (find(e0, first) && find(e1, second)) out.arrayStride = second.offset - first.offset;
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
        direct[path] = {m.offset, m.arrayStride > 0 ? m.arrayStride : -1, m.matrixStride > 0 ? m.matrixStride : -1,
                        m.rowMajor, false};
        // Elements of an array GL reports as one entry (SPIR-V members list their elements themselves).
        for (int64_t k = 0; m.arrayStride > 0 && k < m.arraySize; ++k) {
            const std::string element = path + "[" + std::to_string(k) + "]";
            if (paths.count(element) && !direct.count(element))
                direct[element] = {m.offset + k * m.arrayStride, -1, m.matrixStride > 0 ? m.matrixStride : -1,
                                   m.rowMajor, false};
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

/// "offset: reflected 16, gl-egl 32 (derived), spirv 16"
std::string line(const std::string& shape, const std::string& label, const std::string& path, const char* what,
                 int64_t expected, const NamedSource& tested, const std::vector<NamedSource>& others,
                 int64_t DriverValues::*member) {
    auto valueIn = [&](const NamedSource& s) {
        auto it = s.values->byPath.find(path);
        if (it == s.values->byPath.end()) return std::string("missing");
        return number(it->second.*member) + (it->second.derived ? " (derived)" : "");
    };
    std::string out = "shape " + shape + ", " + label + ", path '" + path + "', " + what + ": reflected " +
                      std::to_string(expected) + ", " + tested.name + " " + valueIn(tested);
    for (const NamedSource& o : others)
        if (o.values) out += ", " + o.name + " " + valueIn(o);
    return out;
}

}  // namespace

std::vector<std::string> compareBuffer(const std::string& shape, const ReflectedBuffer& reflected,
                                       const NamedSource& tested, const std::vector<NamedSource>& others,
                                       size_t& compared) {
    std::vector<std::string> problems;
    const ResolvedBuffer& got = *tested.values;
    for (const std::string& name : got.unmatched)
        problems.push_back("shape " + shape + ", " + reflected.label + ": " + tested.name + " reports member '" +
                           name + "' that reflection has no path for");
    for (const UniformField& f : reflected.fields) {
        ++compared;
        auto it = got.byPath.find(f.path);
        if (it == got.byPath.end()) {
            problems.push_back(line(shape, reflected.label, f.path, "offset", f.offset, tested, others,
                                    &DriverValues::offset) +
                               " (the driver has no member for this path)");
            continue;
        }
        const DriverValues& v = it->second;
        if (v.offset != f.offset)
            problems.push_back(line(shape, reflected.label, f.path, "offset", f.offset, tested, others, &DriverValues::offset));
        if (f.kind == LayoutKind::Array && v.arrayStride >= 0 && v.arrayStride != f.arrayStride)
            problems.push_back(line(shape, reflected.label, f.path, "array stride", f.arrayStride, tested, others,
                                    &DriverValues::arrayStride));
        if (f.kind == LayoutKind::Array && v.arrayStride < 0 && f.arrayCount >= 2)
            problems.push_back(line(shape, reflected.label, f.path, "array stride", f.arrayStride, tested, others,
                                    &DriverValues::arrayStride) + " (no stride from the driver)");
        if (f.kind == LayoutKind::Matrix && v.matrixStride != f.matrixStride)
            problems.push_back(line(shape, reflected.label, f.path, "matrix stride", f.matrixStride, tested, others,
                                    &DriverValues::matrixStride));
        // Facet's row-major matrix is emitted as a column-major GLSL matrix of its rows (docs/layout.md), so the
        // driver's storage flag is the opposite of the reflected one.
        const int emittedRowMajor = f.matrixLayout == MatrixLayout::ColumnMajor ? 1 : 0;
        if (f.kind == LayoutKind::Matrix && v.rowMajor >= 0 && v.rowMajor != emittedRowMajor)
            problems.push_back(line(shape, reflected.label, f.path, "GLSL row_major flag", emittedRowMajor, tested,
                                    others, &DriverValues::rowMajor));
    }
    if (reflected.kind == BufferKind::Uniform && got.dataSize >= 0 && got.dataSize != reflected.size)
        problems.push_back("shape " + shape + ", " + reflected.label + ": buffer size reflected " +
                           std::to_string(reflected.size) + ", " + tested.name + " " + std::to_string(got.dataSize));
    if (reflected.kind == BufferKind::Storage && got.elementStride >= 0 && got.elementStride != reflected.size)
        problems.push_back("shape " + shape + ", " + reflected.label + ": element stride reflected " +
                           std::to_string(reflected.size) + ", " + tested.name + " " +
                           std::to_string(got.elementStride));
    return problems;
}

}  // namespace facet::layoutdriver
