// Reflection and emitted code agree: the Offset decorations glslang gives the uniform and storage blocks of
// the emitted Vulkan GLSL equal the offsets layout/ computed (what reflection reports and the RHI writes), for
// every member of every block the shader uses, nested structs and arrays of structs included.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "SemaTestUtil.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"
#include "facet/compiler/lower/LowerToIr.h"
#include "facet/compiler/passes/Specialize.h"
#include "facet/compiler/targets/GlslEmitter.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::compiler::testing {
namespace {

using Offsets = std::map<std::string, uint32_t>;

std::string join(const std::string& path, const std::string& name) { return path.empty() ? name : path + "." + name; }

/// The member offsets of the blocks in a SPIR-V module, by (set, binding): each block's members by path.
class SpirvBlocks {
public:
    explicit SpirvBlocks(const std::vector<uint32_t>& words) {
        for (size_t at = 5; at < words.size();) {
            const uint32_t count = words[at] >> 16, op = words[at] & 0xffff;
            const uint32_t* w = &words[at + 1];
            switch (op) {
                case 6:
                    memberNames[{w[0], w[1]}] = reinterpret_cast<const char*>(&w[2]);
                    break;                                            // OpMemberName
                case 71:                                              // OpDecorate
                    if (w[1] == 2 || w[1] == 3) blocks.insert(w[0]);  // Block, BufferBlock
                    if (w[1] == 6) arrayStride[w[0]] = w[2];
                    if (w[1] == 34) set[w[0]] = w[2];
                    if (w[1] == 33) binding[w[0]] = w[2];
                    break;
                case 72:  // OpMemberDecorate
                    if (w[2] == 35) memberOffset[{w[0], w[1]}] = w[3];
                    if (w[2] == 7) memberMatrixStride[{w[0], w[1]}] = w[3];
                    break;
                case 30:
                    structs[w[0]] = std::vector<uint32_t>(w + 1, w + count - 1);
                    break;  // OpTypeStruct
                case 28:
                    arrays[w[0]] = {w[1], w[2]};
                    break;  // OpTypeArray
                case 29:
                    arrays[w[0]] = {w[1], 0};
                    break;  // OpTypeRuntimeArray
                case 43:
                    constants[w[1]] = w[2];
                    break;  // OpConstant
                case 32:
                    pointee[w[0]] = w[2];
                    break;  // OpTypePointer
                case 59:
                    variables.push_back({w[1], w[0]});
                    break;  // OpVariable
                default:
                    break;
            }
            at += count ? count : 1;
        }
    }

    /// (set, binding) -> offsets of the block's members; a block of one struct member (the emitter's data
    /// blocks, `uniform X_Block { T x; }`) is flattened from that struct, as layout paths are.
    std::map<std::pair<uint32_t, uint32_t>, Offsets> blockOffsets() const {
        std::map<std::pair<uint32_t, uint32_t>, Offsets> out;
        for (const auto& [id, pointerType] : variables) {
            auto p = pointee.find(pointerType);
            if (p == pointee.end() || !blocks.count(p->second) || !set.count(id)) continue;
            Offsets offsets;
            const std::vector<uint32_t>& members = structs.at(p->second);
            const bool wrapper =
                members.size() == 1 && structs.count(members[0]) && memberNames.at({p->second, 0}) != "data";
            if (wrapper)
                flatten(members[0], 0, "", offsets);
            else
                flatten(p->second, 0, "", offsets);
            out[{set.at(id), binding.at(id)}] = offsets;
        }
        return out;
    }

private:
    void flatten(uint32_t type, uint32_t base, const std::string& path, Offsets& out) const {
        const std::vector<uint32_t>& members = structs.at(type);
        for (uint32_t i = 0; i < members.size(); ++i) {
            auto offset = memberOffset.find({type, i});
            if (offset == memberOffset.end()) continue;
            std::string name = memberNames.count({type, i}) ? memberNames.at({type, i}) : std::to_string(i);
            const std::string p = name == "data" && path.empty() ? "" : join(path, name);  // buffer element root
            const uint32_t at = base + offset->second;
            if (!p.empty()) out[p] = at;
            if (auto m = memberMatrixStride.find({type, i}); m != memberMatrixStride.end() && !p.empty())
                out[p + "#matrixStride"] = m->second;
            if (auto a = arrayStride.find(members[i]); a != arrayStride.end() && !p.empty())
                out[p + "#arrayStride"] = a->second;
            element(members[i], at, p, out);
        }
    }
    void element(uint32_t type, uint32_t at, const std::string& path, Offsets& out) const {
        if (structs.count(type)) return flatten(type, at, path, out);
        auto array = arrays.find(type);
        if (array == arrays.end() || !structs.count(array->second.first)) return;
        const uint32_t length = array->second.second ? constants.at(array->second.second) : 1;
        for (uint32_t k = 0; k < length; ++k) {
            const std::string p = path.empty() ? "" : path + "[" + std::to_string(k) + "]";
            flatten(array->second.first, at + k * arrayStride.at(type), p, out);
        }
    }

    std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> memberOffset, memberMatrixStride;
    std::set<uint32_t> blocks;
    std::map<uint32_t, uint32_t> arrayStride, set, binding, constants, pointee;
    std::map<uint32_t, std::vector<uint32_t>> structs;
    std::map<uint32_t, std::pair<uint32_t, uint32_t>> arrays;
    std::vector<std::pair<uint32_t, uint32_t>> variables;  // (id, pointer type)
};

void flattenLayout(const layout::TypeLayout& node, uint32_t base, const std::string& path, Offsets& out) {
    for (const layout::TypeLayout& f : node.fields) {
        if (!f.hasData) continue;
        const std::string p = join(path, f.name);
        const uint32_t at = base + f.offset;
        out[p] = at;
        if (f.kind == layout::LayoutKind::Matrix) out[p + "#matrixStride"] = f.matrixStride;
        if (f.kind == layout::LayoutKind::Array) out[p + "#arrayStride"] = f.arrayStride;
        if (f.kind == layout::LayoutKind::Array && !f.element.empty() &&
            f.element[0].kind == layout::LayoutKind::Matrix)
            out[p + "#matrixStride"] = f.element[0].matrixStride;
        if (f.kind == layout::LayoutKind::Struct) flattenLayout(f, at, p, out);
        if (f.kind == layout::LayoutKind::Array && !f.element.empty() &&
            f.element[0].kind == layout::LayoutKind::Struct)
            for (uint32_t k = 0; k < f.arrayCount; ++k)
                flattenLayout(f.element[0], at + k * f.arrayStride, p + "[" + std::to_string(k) + "]", out);
    }
}

/// What layout/ says is at (set, binding): a block's uniform data, a uniform buffer's U or a storage buffer's T.
std::optional<Offsets> layoutOffsets(const layout::ProgramBindingLayout& program, uint32_t set, uint32_t binding) {
    for (const layout::ProgramBlock& b : program.blocks) {
        if (b.vkSet != set) continue;
        Offsets out;
        if (binding == b.layout.uniformVkBinding) {
            for (const layout::UniformField& f : b.layout.uniformFields) {
                out[f.path] = f.offset;
                if (f.kind == layout::LayoutKind::Matrix) out[f.path + "#matrixStride"] = f.matrixStride;
                if (f.kind == layout::LayoutKind::Array) out[f.path + "#arrayStride"] = f.arrayStride;
            }
            return out;
        }
        for (const layout::SlotLayout& s : b.layout.slots) {
            if (s.vkBinding != binding || s.resource.element.empty()) continue;
            const layout::TypeLayout& element = s.resource.element[0];
            if (element.kind == layout::LayoutKind::Struct) flattenLayout(element, 0, "", out);
            return out;
        }
    }
    return std::nullopt;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// Emits `entry` of `source` for Vulkan, compiles it and compares every block member both sides know.
void checkAgreement(const std::string& source, const std::string& entryName, glsl::Stage stage,
                    const std::vector<std::string>& typeArgs = {}) {
    SCOPED_TRACE(entryName);
    std::string text = source;
    for (size_t i = 0; i < typeArgs.size(); ++i)
        text += "\ntypealias SpecializeArg" + std::to_string(i) + " = " + typeArgs[i] + ";\n";
    auto checked = checkSource(text);
    ASSERT_EQ(checked->diagnostics(), "");
    std::vector<ast::GenericArg> args;
    for (size_t i = 0; i < typeArgs.size(); ++i)
        ast::walkPreorder(*checked->module, [&](const ast::Node& n) {
            if (auto* a = n.as<ast::TypeAliasDecl>();
                a && a->name.text() == "SpecializeArg" + std::to_string(i) && a->checked) {
                ast::GenericArg g;
                g.type = a->checked->type->kind == ast::TypeKind::TypeOf ? a->checked->type->element : a->checked->type;
                args.push_back(g);
            }
        });
    auto generic = lowerToIr({checked->module}, *checked->checker, checked->sink);
    ir::Function* entry = generic->findFunction(entryName);
    ASSERT_NE(entry, nullptr);
    layout::TypeLayoutBuilder builder(*checked->checker);
    auto program = layout::layoutProgram(
        layout::globalParameters(*checked->module),
        layout::entryPointParameters(*static_cast<const ast::FuncDecl*>(entry->decl), *checked->checker, args), builder,
        targets::collectTextureSamplerUses(*generic));
    ASSERT_TRUE(program.ok()) << program.message();
    auto kernel = specializeEntryPoint(*generic, *entry, args, *checked->checker, checked->sink);
    ASSERT_TRUE(kernel.ok()) << checked->diagnostics();
    auto code = targets::emitGlsl(*kernel.value(), *kernel.value()->findFunction(entryName), program.value(),
                                  targets::GlslFlavor::Vulkan, checked->sink);
    ASSERT_TRUE(code.ok()) << checked->diagnostics();
    auto spirv = glsl::compileGlslToSpirv(stage, code.value());
    ASSERT_TRUE(spirv.ok()) << spirv.message();
    size_t compared = 0;
    for (const auto& [where, offsets] : SpirvBlocks(spirv.value()).blockOffsets()) {
        auto expected = layoutOffsets(program.value(), where.first, where.second);
        ASSERT_TRUE(expected.has_value()) << "no layout block at set " << where.first << " binding " << where.second;
        for (const auto& [path, offset] : offsets) {
            auto it = expected->find(path);
            if (it == expected->end()) continue;
            EXPECT_EQ(offset, it->second) << path << " at set " << where.first << " binding " << where.second;
            ++compared;
        }
    }
    EXPECT_GT(compared, 3u) << code.value();
    ::testing::Test::RecordProperty("compared", int(compared));
}

std::string golden(const std::string& name) {
    std::string text =
        readFile(std::filesystem::path(FACET_SOURCE_DIR) / "tests/compiler/glsl/golden" / (name + ".slang"));
    return text.substr(text.find('\n') + 1);  // without the //FACETC-ARGS line
}

TEST(LayoutAgreement, ParameterBlocksNestedStructsAndConstantBuffers) {
    checkAgreement(golden("parameter-blocks"), "fsMain", glsl::Stage::Fragment);
}

TEST(LayoutAgreement, MatricesInCBuffersAndStorageBuffers) {
    checkAgreement(golden("matrices"), "csMain", glsl::Stage::Compute);
}

TEST(LayoutAgreement, LooseUniformsAndCBuffers) {
    checkAgreement(golden("textures-samplers") +
                       "\ncbuffer Extra { float3 a; float b; float2 c[3]; float4x3 m; };\n"
                       "[shader(\"fragment\")] float4 extra() : SV_Target { return float4(a, b) + c[2].xyxy + "
                       "m[1].xyzx + tint * exposure; }\n",
                   "extra", glsl::Stage::Fragment);
}

TEST(LayoutAgreement, ThePapersForwardPass) {
    checkAgreement(golden("forward-shading"), "forwardPass", glsl::Stage::Fragment,
                   {"TexturedLambertian", "LightPair<DirectionalLight, LightArray<PointLight, 3> >"});
}

}  // namespace
}  // namespace facet::compiler::testing
