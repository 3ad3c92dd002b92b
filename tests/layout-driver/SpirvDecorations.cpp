#include "SpirvDecorations.h"

#include <set>
#include <string>

namespace facet::layoutdriver {
namespace {

// The opcodes and decorations read here (SPIR-V specification, sections 3.20 and 3.32).
enum Op : uint32_t {
    OpName = 5,
    OpMemberName = 6,
    OpTypeVector = 23,
    OpTypeMatrix = 24,
    OpTypeArray = 28,
    OpTypeRuntimeArray = 29,
    OpTypeStruct = 30,
    OpTypePointer = 32,
    OpConstant = 43,
    OpVariable = 59,
    OpDecorate = 71,
    OpMemberDecorate = 72,
};
enum Decoration : uint32_t {
    Block = 2,
    BufferBlock = 3,
    RowMajor = 4,
    ColMajor = 5,
    ArrayStride = 6,
    MatrixStride = 7,
    Binding = 33,
    DescriptorSet = 34,
    Offset = 35,
};

using MemberKey = std::pair<uint32_t, uint32_t>;  // (struct type, member index)

struct Module {
    std::map<uint32_t, std::string> names;
    std::map<MemberKey, std::string> memberNames;
    std::map<MemberKey, uint32_t> offsets, matrixStrides;
    std::map<MemberKey, int> rowMajor;
    std::map<uint32_t, uint32_t> arrayStrides, sets, bindings, constants, pointees;
    std::set<uint32_t> blocks;
    std::map<uint32_t, uint32_t> vectorSizes;                    // vector type -> components
    std::map<uint32_t, std::pair<uint32_t, uint32_t>> matrices;  // type -> (column type, column count)
    std::map<uint32_t, std::vector<uint32_t>> structs;
    std::map<uint32_t, std::pair<uint32_t, uint32_t>> arrays;  // type -> (element, length id; 0 = runtime)
    std::vector<std::pair<uint32_t, uint32_t>> variables;      // (id, pointer type)

    explicit Module(const std::vector<uint32_t>& words) {
        for (size_t at = 5; at < words.size();) {
            const uint32_t count = words[at] >> 16, op = words[at] & 0xffff;
            if (count == 0 || at + count > words.size()) break;
            const uint32_t* w = &words[at + 1];
            const std::vector<uint32_t> operands(w, w + count - 1);
            read(op, operands);
            at += count;
        }
    }

    void read(uint32_t op, const std::vector<uint32_t>& w) {
        auto text = [&](size_t from) { return std::string(reinterpret_cast<const char*>(w.data() + from)); };
        switch (op) {
            case OpName:
                names[w[0]] = text(1);
                break;
            case OpMemberName:
                memberNames[{w[0], w[1]}] = text(2);
                break;
            case OpTypeVector:
                vectorSizes[w[0]] = w[2];
                break;
            case OpTypeMatrix:
                matrices[w[0]] = {w[1], w[2]};
                break;
            case OpTypeArray:
                arrays[w[0]] = {w[1], w[2]};
                break;
            case OpTypeRuntimeArray:
                arrays[w[0]] = {w[1], 0};
                break;
            case OpTypeStruct:
                structs[w[0]] = std::vector<uint32_t>(w.begin() + 1, w.end());
                break;
            case OpTypePointer:
                pointees[w[0]] = w[2];
                break;
            case OpConstant:
                constants[w[1]] = w[2];
                break;
            case OpVariable:
                variables.push_back({w[1], w[0]});
                break;
            case OpDecorate:
                if (w[1] == Block || w[1] == BufferBlock) blocks.insert(w[0]);
                if (w[1] == ArrayStride) arrayStrides[w[0]] = w[2];
                if (w[1] == DescriptorSet) sets[w[0]] = w[2];
                if (w[1] == Binding) bindings[w[0]] = w[2];
                break;
            case OpMemberDecorate:
                if (w[2] == Offset) offsets[{w[0], w[1]}] = w[3];
                if (w[2] == MatrixStride) matrixStrides[{w[0], w[1]}] = w[3];
                if (w[2] == RowMajor) rowMajor[{w[0], w[1]}] = 1;
                if (w[2] == ColMajor) rowMajor[{w[0], w[1]}] = 0;
                break;
            default:
                break;
        }
    }

    bool holdsStruct(uint32_t type) const {
        if (structs.count(type)) return true;
        auto a = arrays.find(type);
        return a != arrays.end() && holdsStruct(a->second.first);
    }
    /// The matrix type inside `type` (itself or an array's element), 0 when none.
    uint32_t matrixIn(uint32_t type) const {
        if (matrices.count(type)) return type;
        auto a = arrays.find(type);
        return a != arrays.end() ? matrixIn(a->second.first) : 0;
    }

    /// The members of struct `type` at `base`, names under `prefix`; a member's matrix decorations apply to
    /// the matrices of an array member too.
    void flatten(uint32_t type, int64_t base, const std::string& prefix, DriverBuffer& out) const {
        const std::vector<uint32_t>& members = structs.at(type);
        for (uint32_t i = 0; i < members.size(); ++i) {
            auto offset = offsets.find({type, i});
            if (offset == offsets.end()) continue;
            auto name = memberNames.find({type, i});
            const std::string member = name != memberNames.end() ? name->second : std::to_string(i);
            DriverMember m;
            m.name = prefix.empty() ? member : prefix + "." + member;
            m.offset = base + offset->second;
            if (uint32_t matrix = matrixIn(members[i])) {
                auto stride = matrixStrides.find({type, i});
                m.matrixStride = stride != matrixStrides.end() ? stride->second : 0;
                // SPIR-V matrices are columns of vectors; RowMajor stores the rows instead.
                const int64_t columns = matrices.at(matrix).second, rows = vectorSizes.at(matrices.at(matrix).first);
                const bool rowMajorStorage = rowMajor.count({type, i}) && rowMajor.at({type, i}) == 1;
                m.storedVectors = rowMajorStorage ? rows : columns;
                m.vectorSize = rowMajorStorage ? columns : rows;
            }
            descend(members[i], m, out);
        }
    }

    /// Records `m` (of `type`) and what it holds: a struct's members, an array's elements.
    void descend(uint32_t type, DriverMember m, DriverBuffer& out) const {
        m.leaf = !holdsStruct(type);
        auto array = arrays.find(type);
        if (array != arrays.end()) {
            auto stride = arrayStrides.find(type);
            m.arrayStride = stride != arrayStrides.end() ? stride->second : 0;
            const bool runtime = array->second.second == 0;
            m.arraySize = runtime ? 1 : constants.at(array->second.second);
            if (runtime) out.elementStride = m.arrayStride;
        }
        out.members.push_back(m);
        if (structs.count(type)) return flatten(type, m.offset, m.name, out);
        if (array == arrays.end()) return;
        for (int64_t k = 0; k < m.arraySize; ++k) {
            DriverMember e = m;
            e.name = m.name + "[" + std::to_string(k) + "]";
            e.offset = m.offset + k * m.arrayStride;
            e.arrayStride = 0;
            e.arraySize = 0;
            descend(array->second.first, e, out);
        }
    }
};

}  // namespace

std::map<std::pair<uint32_t, uint32_t>, DriverBuffer> spirvBuffers(const std::vector<uint32_t>& words) {
    const Module module(words);
    std::map<std::pair<uint32_t, uint32_t>, DriverBuffer> out;
    for (const auto& [id, pointerType] : module.variables) {
        auto pointee = module.pointees.find(pointerType);
        if (pointee == module.pointees.end() || !module.blocks.count(pointee->second)) continue;
        if (!module.sets.count(id) || !module.bindings.count(id)) continue;
        DriverBuffer buffer;
        auto name = module.names.find(pointee->second);
        buffer.name = name != module.names.end() ? name->second : "block " + std::to_string(id);
        module.flatten(pointee->second, 0, "", buffer);
        out[{module.sets.at(id), module.bindings.at(id)}] = std::move(buffer);
    }
    return out;
}

}  // namespace facet::layoutdriver
