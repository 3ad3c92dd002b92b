// The reflection JSON read back as another tool would (nlohmann-json) and checked against the program's binding
// layout, for every target: "format" and "version"; Facet's blocks; slangc's shape (parameters, bindings by
// kind, nested blocks' sets, entry-point parameters, thread-group sizes) and its "facet:gl" keys. The expected
// values come from CompiledProgram::bindings and kernels, never from the writer: each slot and each uniform
// field is found in the JSON by its path, adding up the relative indices and offsets slangc's shape gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

// Read with at(): a key or index the JSON lacks throws, and gtest reports it as a failure.
#include <nlohmann/json.hpp>

#include "facet/compiler/ReflectionJson.h"
#include "facet/compiler/Session.h"

namespace facet::compiler::testing {
namespace {

namespace fs = std::filesystem;
using layout::ProgramBlock;
using nlohmann::json;

// A compute program with every kind of binding: a block holding plain data, textures, samplers, storage
// buffers, a storage image, a nested ConstantBuffer, an array of structs of resources and a nested block;
// loose globals of every class, a loose struct of data and textures; uniform entry-point parameters (data, a
// buffer, a block); a thread-group size.
constexpr const char* kEverything = R"(
struct Light { float3 color; float intensity; };
struct Tuning { float exposure; float gamma; };
struct Surface { Texture2D albedo; SamplerState samp; };
struct Inner { float4 tint; Texture2D maps[2]; SamplerState innerSampler; };
struct Scene {
    float4 ambient;
    Texture2D sky;
    SamplerState linearSampler;
    StructuredBuffer<Light> lights;
    RWStructuredBuffer<float> results;
    RWTexture2D<float4> image;
    ConstantBuffer<Tuning> tuning;
    float3 weights[3];
    Surface surfaces[2];
    ParameterBlock<Inner> inner;
};
ParameterBlock<Scene> gScene;
struct LooseMix { float4 tint; Texture2D tex; TextureCube sky; };
LooseMix gMix;
float gLooseScale;
Texture2D gLooseTexture;
SamplerState gLooseSampler;
cbuffer Globals { float4 gBias; uint gCount; };
RWStructuredBuffer<float> gOut;

[numthreads(8, 4, 2)]
void computeMain(uint3 id : SV_DispatchThreadID, uniform float entryScale, uniform ParameterBlock<Tuning> entryBlock,
                 uniform RWStructuredBuffer<float> entryOut) {
    float2 uv = float2(id.xy) / 8.0;
    float4 c = gScene.ambient * gScene.tuning.exposure + gScene.sky.SampleLevel(gScene.linearSampler, uv, 0);
    c += gScene.surfaces[1].albedo.SampleLevel(gScene.surfaces[1].samp, uv, 0) * gScene.lights[0].intensity;
    c += gScene.inner.maps[1].SampleLevel(gScene.inner.innerSampler, uv, 0) * gScene.inner.tint;
    c += gLooseTexture.SampleLevel(gLooseSampler, uv, 0) * gLooseScale + gBias * float(gCount);
    c += gMix.tex.SampleLevel(gLooseSampler, uv, 0) * gMix.tint + gMix.sky.SampleLevel(gLooseSampler, c.xyz, 0);
    gScene.results[id.x] = c.x + gScene.weights[2].y;
    gScene.image[id.xy] = c;
    gOut[id.x] = c.y * entryScale * entryBlock.gamma;
    entryOut[id.x] = c.z;
}
)";

// A vertex + fragment program whose fragment entry takes a block and data as uniform parameters. (A texture
// and a sampler as entry parameters are left out: GL has no combined pair for them yet, an E0002.)
constexpr const char* kTwoStages = R"(
struct Camera { float4x4 viewProj; };
struct Material { float4 color; Texture2D map; SamplerState samp; };
ParameterBlock<Camera> gCamera;
Texture2D overlay;
SamplerState overlaySampler;

struct VertexOut { float4 position : SV_Position; float2 uv : TEXCOORD0; };

[shader("vertex")]
VertexOut vertexMain(float3 position : POSITION, float2 uv : TEXCOORD0) {
    VertexOut o;
    o.position = mul(gCamera.viewProj, float4(position, 1));
    o.uv = uv;
    return o;
}

[shader("fragment")]
float4 fragmentMain(VertexOut v, uniform ParameterBlock<Material> material, uniform float strength) : SV_Target {
    return material.color * material.map.Sample(material.samp, v.uv) + overlay.Sample(overlaySampler, v.uv) * strength;
}
)";

struct ProgramSource {
    std::string name;
    std::string path;  // a file; empty: `text`
    std::string text;
    std::vector<std::pair<std::string, Stage>> entries;
    std::vector<std::string> args;
};

std::vector<ProgramSource> programs() {
    const fs::path golden = fs::path(FACET_SOURCE_DIR) / "tests/compiler/api/golden";
    const fs::path paper = fs::path(FACET_SOURCE_DIR) / "tests/compiler/sema/accept/paper/forward_pass.slang";
    return {
        {"everything", "", kEverything, {{"computeMain", Stage::Compute}}, {}},
        {"two-stages", "", kTwoStages, {{"vertexMain", Stage::Vertex}, {"fragmentMain", Stage::Fragment}}, {}},
        {"material-blocks",
         (golden / "material-blocks.slang").string(),
         "",
         {{"vertexMain", Stage::Vertex}, {"fragmentMain", Stage::Fragment}},
         {}},
        {"compute-buffers", (golden / "compute-buffers.slang").string(), "", {{"computeMain", Stage::Compute}}, {}},
        {"std140-shapes", (golden / "std140-shapes.slang").string(), "", {{"computeMain", Stage::Compute}}, {}},
        {"paper-forward-pass",
         paper.string(),
         "",
         {{"forwardPass", Stage::Fragment}},
         {"TexturedLambertian", "LightPair<DirectionalLight,LightArray<PointLight,4>>"}},
    };
}

/// The binding of `var` of one kind: "binding" when it has one kind, one of "bindings" when several.
const json* bindingOf(const json& var, std::string_view kind) {
    if (var.contains("binding") && var.at("binding").at("kind") == kind) return &var.at("binding");
    if (var.contains("bindings"))
        for (const json& b : var.at("bindings"))
            if (b.at("kind") == kind) return &b;
    return nullptr;
}

const json* findNamed(const json& list, std::string_view name) {
    for (const json& v : list)
        if (v.value("name", "") == name) return &v;
    return nullptr;
}

const json& unwrapArrays(const json& type) {
    const json* t = &type;
    while ((*t).at("kind") == "array") t = &(*t).at("elementType");
    return *t;
}

std::vector<std::string> split(const std::string& path) {
    std::vector<std::string> parts(1);
    for (char c : path) {
        if (c == '.')
            parts.emplace_back();
        else
            parts.back() += c;
    }
    return parts;
}

/// Where a path leads and what its relative indices and offsets add up to.
struct Resolved {
    const json* var = nullptr;
    int64_t slot = 0;       // descriptorTableSlot indices added up
    int64_t offset = 0;     // uniform offsets added up
    int64_t space = 0;      // subElementRegisterSpace indices added up
    int64_t instances = 1;  // the element counts of the arrays on the way multiplied
    std::string error;
};

void add(Resolved& r, const json& var) {
    if (const json* b = bindingOf(var, "descriptorTableSlot")) r.slot += (*b).at("index").get<int64_t>();
    if (const json* b = bindingOf(var, "uniform")) r.offset += (*b).at("offset").get<int64_t>();
    if (const json* b = bindingOf(var, "subElementRegisterSpace")) r.space += (*b).at("index").get<int64_t>();
    for (const json* t = &var.at("type"); t->at("kind") == "array"; t = &t->at("elementType"))
        r.instances *= t->at("elementCount").get<int64_t>();
}

/// Follows `segments` from `start` (a parameter, already counted in `r`) through struct fields and arrays.
Resolved follow(Resolved r, const std::vector<std::string>& segments, size_t from) {
    for (size_t i = from; i < segments.size(); ++i) {
        const json& type = unwrapArrays((*r.var).at("type"));
        const json* container = &type;
        if (type.at("kind") == "parameterBlock" || type.at("kind") == "constantBuffer")
            container = &type.at("elementType");
        if ((*container).at("kind") != "struct" || !container->contains("fields")) {
            r.error = "'" + segments[i] + "': its parent is no struct";
            return r;
        }
        const json* field = findNamed((*container).at("fields"), segments[i]);
        if (!field) {
            r.error = "no field '" + segments[i] + "'";
            return r;
        }
        r.var = field;
        add(r, *field);
    }
    return r;
}

class ReflectionJsonSchema : public ::testing::TestWithParam<std::tuple<size_t, Target>> {
protected:
    void SetUp() override {
        const ProgramSource source = programs()[std::get<0>(GetParam())];
        SessionDesc desc;
        if (!source.path.empty()) desc.searchPaths = {fs::path(source.path).parent_path().string()};
        m_session = std::make_unique<Session>(desc);
        auto module = source.path.empty() ? m_session->loadModuleFromSource(source.name + ".slang", source.text)
                                          : m_session->loadModuleFromFile(source.path);
        ASSERT_TRUE(module.ok()) << module.message();
        ProgramRequest request;
        request.target = std::get<1>(GetParam());
        for (const auto& [name, stage] : source.entries) {
            auto entry = m_session->findEntryPoint(*module.value(), name, stage);
            ASSERT_TRUE(entry.ok()) << entry.message();
            request.entryPoints.push_back(entry.value());
        }
        for (const std::string& arg : source.args) {
            auto type = m_session->findType(*module.value(), arg);
            ASSERT_TRUE(type.ok()) << type.message();
            request.args.push_back(SpecializationArg::ofType(type.value()));
        }
        auto program = m_session->compileProgram(request);
        ASSERT_TRUE(program.ok()) << program.message();
        m_program = program.value();
        m_doc = json::parse(reflectionJson(*m_program, source.name + ".slang"));
    }

    /// Every top-level parameter list: the globals' and each entry point's.
    std::vector<const json*> parameterLists() const {
        std::vector<const json*> lists = {&m_doc.at("parameters")};
        for (const json& e : m_doc.at("entryPoints"))
            if (e.contains("parameters")) lists.push_back(&e.at("parameters"));
        return lists;
    }

    /// A loose parameter (first segment of a path of the loose block), with its absolute binding.
    Resolved looseRoot(const std::string& name) const {
        Resolved r;
        for (const json* list : parameterLists())
            if (const json* p = findNamed(*list, name)) r.var = p;
        if (!r.var)
            r.error = "no parameter '" + name + "'";
        else
            add(r, *r.var);
        return r;
    }

    /// A path inside block `index`: from its element (a block parameter) or from the loose parameters.
    Resolved resolve(size_t index, const std::string& path) const {
        const ProgramBlock& block = m_program->bindings.blocks[index];
        std::vector<std::string> segments = split(path);
        if (block.loose) {
            Resolved r = looseRoot(segments[0]);
            return r.error.empty() ? follow(r, segments, 1) : r;
        }
        Resolved r;
        r.var = m_blockVars.at(index);
        return follow(r, segments, 0);
    }

    /// The parameter or field that stands for each non-loose block, checking its set on the way (parents come
    /// before their nested blocks).
    void findBlocks() {
        const json& doc = m_doc;  // const: reading never inserts
        const auto& blocks = m_program->bindings.blocks;
        m_blockVars.assign(blocks.size(), nullptr);
        for (size_t i = 0; i < blocks.size(); ++i) {
            const ProgramBlock& b = blocks[i];
            if (b.loose) continue;
            Resolved r;
            int64_t parentSet = 0;
            if (b.parent < 0) {
                const json& list = b.entryPoint < 0 ? doc.at("parameters")
                                                    : doc.at("entryPoints").at(size_t(b.entryPoint)).at("parameters");
                r.var = findNamed(list, b.parameterName);
                ASSERT_NE(r.var, nullptr) << "block parameter " << b.parameterName;
                add(r, *r.var);
            } else {
                const ProgramBlock& parent = blocks[size_t(b.parent)];
                parentSet = parent.vkSet;
                r = resolve(size_t(b.parent), b.parameterName.substr(parent.parameterName.size() + 1));
                ASSERT_TRUE(r.error.empty()) << b.parameterName << ": " << r.error;
                r.space = bindingOf(*r.var, "subElementRegisterSpace")
                              ? (*bindingOf(*r.var, "subElementRegisterSpace")).at("index").get<int64_t>()
                              : -1;
            }
            const json* set = bindingOf(*r.var, "subElementRegisterSpace");
            ASSERT_NE(set, nullptr) << b.parameterName << " has no set";
            EXPECT_EQ(parentSet + r.space, b.vkSet) << b.parameterName;
            for (size_t c = 0; c < layout::kGlBindingClassCount; ++c) {
                const char* key = kGlKeys[c];
                EXPECT_EQ((*set).at("facet:gl").at("base").at(key), b.glBase[c])
                    << b.parameterName << " GL base " << key;
                EXPECT_EQ((*set).at("facet:gl").at("count").at(key), b.layout.glRange[c])
                    << b.parameterName << " " << key;
            }
            const json& type = (*r.var).at("type");
            EXPECT_EQ(type.at("kind"), "parameterBlock") << b.parameterName;
            if (b.layout.uniformSize > 0) {
                const json* ubo = bindingOf(type.at("containerVarLayout"), "descriptorTableSlot");
                ASSERT_NE(ubo, nullptr) << b.parameterName << " has uniform data but no uniform buffer";
                EXPECT_EQ((*ubo).at("index"), b.layout.uniformVkBinding) << b.parameterName;
                EXPECT_EQ((*ubo).at("facet:gl").at("index"), b.glBaseOf(layout::GlBindingClass::UniformBuffer));
                const json* data = bindingOf(type.at("elementVarLayout"), "uniform");
                ASSERT_NE(data, nullptr);
                EXPECT_EQ((*data).at("size"), b.layout.uniformSize) << b.parameterName;
            }
            m_blockVars[i] = r.var;
        }
    }

    static constexpr const char* kGlKeys[] = {"uniformBuffer", "textureUnit", "storageBuffer", "imageUnit"};

    std::unique_ptr<Session> m_session;
    const CompiledProgram* m_program = nullptr;
    json m_doc;
    std::vector<const json*> m_blockVars;
};

TEST_P(ReflectionJsonSchema, NamesItsFormatAndKeepsFacetsShape) {
    const json& doc = m_doc;  // const: reading never inserts
    EXPECT_EQ(doc.at("format"), kReflectionJsonFormat);
    EXPECT_EQ(doc.at("version"), kReflectionJsonVersion);
    EXPECT_EQ(doc.at("target"), targetName(m_program->target));
    const auto& blocks = m_program->bindings.blocks;
    ASSERT_EQ(doc.at("blocks").size(), blocks.size());
    for (size_t i = 0; i < blocks.size(); ++i) {
        EXPECT_EQ(doc.at("blocks").at(i).at("name"), blocks[i].parameterName);
        EXPECT_EQ(doc.at("blocks").at(i).at("vulkan").at("set"), blocks[i].vkSet);
        EXPECT_EQ(doc.at("blocks").at(i).at("slots").size(), blocks[i].layout.slots.size());
    }
}

TEST_P(ReflectionJsonSchema, EntryPointsAsSlangcWritesThem) {
    const json& doc = m_doc;  // const: reading never inserts
    ASSERT_EQ(doc.at("entryPoints").size(), m_program->kernels.size());
    for (size_t e = 0; e < m_program->kernels.size(); ++e) {
        const Kernel& k = m_program->kernels[e];
        const json& entry = doc.at("entryPoints").at(e);
        EXPECT_EQ(entry.at("name"), k.entryName);
        EXPECT_EQ(entry.at("stage"), shaderStageName(k.stage));
        if (k.stage == Stage::Compute) {
            EXPECT_EQ(entry.at("threadGroupSize"), json::array({k.numThreads[0], k.numThreads[1], k.numThreads[2]}));
        } else {
            EXPECT_FALSE(entry.contains("threadGroupSize"));
        }
        if (entry.contains("parameters")) {
            EXPECT_FALSE(entry.at("parameters").empty()) << "slangc omits an empty list";
        }
    }
}

TEST_P(ReflectionJsonSchema, EveryParameterIsWrittenOnce) {
    const json& doc = m_doc;  // const: reading never inserts
    size_t expected = 0;
    for (const ProgramBlock& b : m_program->bindings.blocks) {
        if (b.loose)
            expected += b.layout.data.fields.size();
        else if (b.parent < 0)
            ++expected;
    }
    size_t written = 0;
    for (const json* list : parameterLists()) written += list->size();
    EXPECT_EQ(written, expected);
    // Each loose parameter sits in the list of the entry point that declares it (or in the globals').
    for (const ProgramBlock& b : m_program->bindings.blocks) {
        if (!b.loose) continue;
        for (size_t i = 0; i < b.layout.data.fields.size(); ++i) {
            int owner = b.fieldEntryPoints.at(i);
            const json& list =
                owner < 0 ? doc.at("parameters") : doc.at("entryPoints").at(size_t(owner)).at("parameters");
            EXPECT_NE(findNamed(list, b.layout.data.fields[i].name), nullptr) << b.layout.data.fields[i].name;
        }
    }
}

TEST_P(ReflectionJsonSchema, EverySlotAtItsBindingOnBothApis) {
    findBlocks();
    if (HasFatalFailure()) return;
    const auto& blocks = m_program->bindings.blocks;
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
        const ProgramBlock& block = blocks[bi];
        // A block element's descriptors start where its elementVarLayout says (after the uniform buffer).
        int64_t elementStart = 0;
        if (!block.loose && !block.layout.slots.empty()) {
            const json* start = bindingOf((*m_blockVars[bi]).at("type").at("elementVarLayout"), "descriptorTableSlot");
            ASSERT_NE(start, nullptr) << block.parameterName;
            elementStart = (*start).at("index");
            EXPECT_EQ((*start).at("count"), block.layout.slots.size()) << block.parameterName;
        }
        for (uint32_t si = 0; si < block.layout.slots.size(); ++si) {
            const layout::SlotLayout& slot = block.layout.slots[si];
            const std::string where = block.parameterName + " slot " + slot.name;
            Resolved r = resolve(bi, slot.name);
            ASSERT_TRUE(r.error.empty()) << where << ": " << r.error;
            const json* binding = bindingOf(*r.var, "descriptorTableSlot");
            ASSERT_NE(binding, nullptr) << where;
            EXPECT_EQ(elementStart + r.slot, slot.vkBinding) << where;
            EXPECT_FALSE(binding->contains("count")) << where << ": one binding, its array size is in the type";
            const json& gl = (*binding).at("facet:gl");
            const json& type = unwrapArrays((*r.var).at("type"));
            switch (slot.kind) {
                case layout::SlotKind::SampledTexture:
                case layout::SlotKind::Sampler: {
                    EXPECT_EQ(type.at("kind"), slot.kind == layout::SlotKind::Sampler ? "samplerState" : "resource")
                        << where;
                    std::vector<uint32_t> units;
                    for (const layout::CombinedPair& p : block.layout.combinedPairs)
                        if ((slot.kind == layout::SlotKind::Sampler ? p.samplerSlot : p.textureSlot) == si)
                            units.push_back(block.glBaseOf(layout::GlBindingClass::TextureUnit) + p.glUnit);
                    EXPECT_EQ(gl.at("class"), "textureUnit") << where;
                    EXPECT_EQ(gl.at("units"), json(units)) << where;
                    break;
                }
                case layout::SlotKind::UniformBuffer:
                    EXPECT_EQ(type.at("kind"), "constantBuffer") << where;
                    EXPECT_EQ(gl.at("class"), "uniformBuffer") << where;
                    EXPECT_EQ(gl.at("index"), block.glBaseOf(layout::GlBindingClass::UniformBuffer) + slot.glIndex);
                    break;
                case layout::SlotKind::StorageBuffer:
                    EXPECT_EQ(type.at("kind"), "resource") << where;
                    EXPECT_EQ(gl.at("class"), "storageBuffer") << where;
                    EXPECT_EQ(gl.at("index"), block.glBaseOf(layout::GlBindingClass::StorageBuffer) + slot.glIndex);
                    EXPECT_EQ(type.value("access", "read"), slot.writable ? "readWrite" : "read") << where;
                    break;
                case layout::SlotKind::StorageImage:
                    EXPECT_EQ(type.at("kind"), "resource") << where;
                    EXPECT_EQ(type.at("access"), "readWrite") << where;
                    EXPECT_EQ(gl.at("class"), "imageUnit") << where;
                    EXPECT_EQ(gl.at("index"), block.glBaseOf(layout::GlBindingClass::ImageUnit) + slot.glIndex);
                    break;
                case layout::SlotKind::CombinedTextureSampler:
                case layout::SlotKind::UniformTexelBuffer:
                    EXPECT_EQ(gl.at("class"), "textureUnit") << where;
                    break;
                case layout::SlotKind::StorageTexelBuffer:
                    EXPECT_EQ(gl.at("class"), "imageUnit") << where;
                    break;
            }
            EXPECT_EQ(r.instances, slot.count) << where << ": the arrays on its path";
        }
    }
}

TEST_P(ReflectionJsonSchema, EveryUniformFieldAtItsOffset) {
    findBlocks();
    if (HasFatalFailure()) return;
    const auto& blocks = m_program->bindings.blocks;
    size_t checked = 0;
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
        for (const layout::UniformField& f : blocks[bi].layout.uniformFields) {
            if (f.path.find('[') != std::string::npos) continue;  // array elements: the array is checked
            const std::string where = blocks[bi].parameterName + " field " + f.path;
            Resolved r = resolve(bi, f.path);
            ASSERT_TRUE(r.error.empty()) << where << ": " << r.error;
            const json* binding = bindingOf(*r.var, "uniform");
            ASSERT_NE(binding, nullptr) << where;
            EXPECT_EQ(r.offset, f.offset) << where;
            EXPECT_EQ((*binding).at("size"), f.size) << where;
            if (f.kind == layout::LayoutKind::Array) {
                EXPECT_EQ((*binding).at("elementStride"), f.arrayStride) << where;
                EXPECT_EQ((*r.var).at("type").at("elementCount"), f.arrayCount) << where;
            }
            ++checked;
        }
    }
    // Every program here has plain data somewhere; a walk that found nothing would prove nothing.
    EXPECT_GT(checked, 0u);
}

INSTANTIATE_TEST_SUITE_P(Programs, ReflectionJsonSchema,
                         ::testing::Combine(::testing::Range<size_t>(0, programs().size()),
                                            ::testing::Values(Target::Spirv, Target::GlslVulkan, Target::GlslOpenGL)),
                         [](const ::testing::TestParamInfo<std::tuple<size_t, Target>>& info) {
                             std::string name =
                                 programs()[std::get<0>(info.param)].name + "_" + targetName(std::get<1>(info.param));
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

}  // namespace
}  // namespace facet::compiler::testing
