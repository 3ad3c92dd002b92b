// Malformed files: assimp-testmodels' deliberately broken ones and files corrupted here. Each must give an
// error that names the file, without crashing; the survey test loads every file assimp ships.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>

#include "Corruption.h"
#include "TestFiles.h"
#include "facet/render/GltfLoader.h"

namespace facet::render {
namespace {

// Every .gltf/.glb under assimp's glTF2 directory, relative, sorted.
std::vector<std::string> allAssimpFiles() {
    std::vector<std::string> files;
    if (!std::filesystem::exists(kAssimpGltfDir)) {
        ADD_FAILURE() << kAssimpGltfDir << " is missing: run scripts/install-deps.sh (package assimp-testmodels)";
        return files;
    }
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kAssimpGltfDir)) {
        std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb"))
            files.push_back(std::filesystem::relative(entry.path(), kAssimpGltfDir).string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(GltfSurvey, EveryAssimpFileLoadsOrFailsWithItsName) {
    std::vector<std::string> files = allAssimpFiles();
    EXPECT_GE(files.size(), 40u);
    for (const std::string& file : files) {
        std::string path = std::string(kAssimpGltfDir) + "/" + file;
        auto scene = loadGltfScene(path);
        if (scene.ok()) {
            std::printf("LOAD  %s: %zu draws, %zu triangles, %zu materials, %zu images, %zu warnings\n", file.c_str(),
                        scene->draws.size(), scene->triangleCount(), scene->materials.size(), scene->images.size(),
                        scene->warnings.size());
            for (const std::string& w : scene->warnings) std::printf("        warning: %s\n", w.c_str());
        } else {
            std::printf("ERROR %s\n        %s\n", file.c_str(), scene.message().c_str());
            EXPECT_EQ(scene.message().rfind(path + ": error: ", 0), 0u) << scene.message();
        }
    }
}


// The error must start with the path and "error:", and mention `what`.
void expectError(const std::string& path, const std::string& what) {
    auto scene = loadGltfScene(path);
    ASSERT_FALSE(scene.ok()) << path << " loaded; expected an error about: " << what;
    EXPECT_EQ(scene.message().rfind(path + ": error: ", 0), 0u) << scene.message();
    EXPECT_NE(scene.message().find(what), std::string::npos) << "expected '" << what << "' in: " << scene.message();
}

TEST(MalformedGltf, AssimpsBrokenFilesAreErrors) {
    const std::map<std::string, std::string> expected = {
        {"IndexOutOfRange/IndexOutOfRange.gltf", "index 255 at position 0 is out of range"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "out of range"},
        {"MissingBin/BoxTextured.gltf", "'BoxTextured0.bin' is missing (buffer 0)"},
        {"RecursiveNodes/RecursiveNodes.gltf", "node cycle"},
        {"SchemaFailures/sceneWrongType.gltf", "'scene' must be an unsigned integer"},
        {"IncorrectVertexArrays/Cube.gltf", "TRIANGLES needs a multiple of 3"},
        {"wrongTypes/badArray.gltf", "'meshes[0].primitives' must be an array"},
        {"wrongTypes/badExtension.gltf", "KHR_texture_transform' must be an object"},
        {"wrongTypes/badNumber.gltf", "normalTexture.scale' must be a number"},
        {"wrongTypes/badObject.gltf", "'materials[0].pbrMetallicRoughness' must be an object"},
        {"wrongTypes/badString.gltf", "'scenes[0].name' must be a string"},
        {"wrongTypes/badUint.gltf", "baseColorTexture.index' must be an unsigned integer"},
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "is not finite"},
        {"draco/2CylinderEngine.gltf", "requires extension KHR_draco_mesh_compression"},
    };
    for (const auto& [file, what] : expected) expectError(assimpModel(file), what);
}

TEST(MalformedGltf, MissingFileIsAnError) {
    expectError(scratchDir() + "/does-not-exist.gltf", "cannot open");
}

TEST(MalformedGltf, TruncatedGlbAtEveryInterestingLength) {
    std::vector<uint8_t> full = readBytes(assimpModel("BoxTextured-glTF-Binary/BoxTextured.glb"));
    ASSERT_GT(full.size(), 1000u);
    for (size_t length : {size_t(0), size_t(3), size_t(12), size_t(19), size_t(20), size_t(64), full.size() / 2,
                          full.size() - 100, full.size() - 1}) {
        std::vector<uint8_t> cut(full.begin(), full.begin() + std::ptrdiff_t(length));
        std::string path = writeScratch("truncated.glb", cut);
        auto scene = loadGltfScene(path);
        ASSERT_FALSE(scene.ok()) << "length " << length;
        EXPECT_EQ(scene.message().rfind(path + ": error: ", 0), 0u) << scene.message();
    }
    expectError(writeScratch("truncated.glb", std::vector<uint8_t>(full.begin(), full.end() - 1)), "truncated GLB");
}

TEST(MalformedGltf, GarbageJson) {
    std::string text = "{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [ {\"mesh\": 0 ";
    expectError(writeScratch("garbage.gltf", std::vector<uint8_t>(text.begin(), text.end())), "invalid JSON");
    std::vector<uint8_t> noise(4096);
    for (size_t i = 0; i < noise.size(); ++i) noise[i] = uint8_t((i * 2654435761u) >> 13);
    expectError(writeScratch("noise.gltf", noise), "invalid JSON");
    expectError(writeScratchJson("array.gltf", nlohmann::json::array({1, 2})), "must be an object");
    expectError(writeScratchJson("noasset.gltf", nlohmann::json::object()), "missing its required 'asset'");
    nlohmann::json v1 = embeddedBox();
    v1["asset"]["version"] = "1.0";
    expectError(writeScratchJson("version1.gltf", v1), "version '1.0' is not supported");
}

TEST(MalformedGltf, HugeCounts) {
    nlohmann::json box = embeddedBox();
    box["accessors"][1]["count"] = 2000000000u;
    expectError(writeScratchJson("huge-count.gltf", box), "count 2000000000 exceeds");
    box = embeddedBox();
    box["accessors"][1]["count"] = 1e30;  // a float: the schema refuses it before anything converts it
    expectError(writeScratchJson("float-count.gltf", box), "'accessors[1].count' must be an unsigned integer");
    box = embeddedBox();
    box["accessors"][1]["count"] = 5000000u;  // fits the limit but not the bufferView
    expectError(writeScratchJson("long-count.gltf", box), "needs bytes");
    box = embeddedBox();
    box["accessors"][1].erase("bufferView");  // all zeros, no storage: a big count must still be bounded
    box["accessors"][1]["count"] = 100000000u;
    expectError(writeScratchJson("zeros-count.gltf", box), "exceeds the supported");
    box = embeddedBox();
    box["buffers"][0]["byteLength"] = 1u << 30;
    expectError(writeScratchJson("huge-buffer.gltf", box), "tinygltf");
}

TEST(MalformedGltf, RangesPastTheEnd) {
    nlohmann::json box = embeddedBox();
    box["accessors"][0]["byteOffset"] = 1000000u;  // the index accessor
    expectError(writeScratchJson("index-offset.gltf", box), "index accessor 0 needs bytes");
    box = embeddedBox();
    box["bufferViews"][1]["byteLength"] = 100000u;
    expectError(writeScratchJson("view-length.gltf", box), "run past the end of buffer 0");
    box = embeddedBox();
    box["bufferViews"][1]["byteStride"] = 4u;
    expectError(writeScratchJson("stride.gltf", box), "byteStride 4 is outside");
    box = embeddedBox();
    box["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 99u;
    expectError(writeScratchJson("attribute-index.gltf", box), "accessor 99 does not exist (4 accessors) (attribute NORMAL)");
    box = embeddedBox();
    box["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 3u;  // the VEC2 texcoords
    expectError(writeScratchJson("attribute-type.gltf", box), "is VEC2 of FLOAT, must be VEC3 of FLOAT (attribute NORMAL)");
    box = embeddedBox();
    box["meshes"][0]["primitives"][0]["material"] = 5u;
    expectError(writeScratchJson("material-index.gltf", box), "material 5 does not exist");
    box = embeddedBox();
    box["nodes"][0]["mesh"] = 3u;
    expectError(writeScratchJson("mesh-index.gltf", box), "mesh 3 does not exist");
    box = embeddedBox();
    box["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 7u;
    expectError(writeScratchJson("texture-index.gltf", box), "texture 7 does not exist");
    box = embeddedBox();
    box["scene"] = 4u;
    expectError(writeScratchJson("scene-index.gltf", box), "the default scene 4 does not exist");
    box = embeddedBox();
    box["nodes"][0]["matrix"] = nlohmann::json::array({1, 0, 0});
    expectError(writeScratchJson("matrix-length.gltf", box), "must have 16 elements");
}

TEST(MalformedGltf, ImageBufferViewPastTheBinChunk) {
    nlohmann::json root;
    std::vector<uint8_t> bin;
    binaryBox(root, bin);
    ASSERT_TRUE(root["images"][0].contains("bufferView"));
    size_t view = root["images"][0]["bufferView"].get<size_t>();
    root["bufferViews"][view]["byteLength"] = bin.size() * 4;
    expectError(writeScratchGlb("image-view.glb", root, bin), "lie outside buffer 0");
    binaryBox(root, bin);
    bin.resize(bin.size() / 2);  // the BIN chunk shorter than buffer 0's byteLength
    expectError(writeScratchGlb("short-bin.glb", root, bin), "the BIN chunk has");
}

TEST(MalformedGltf, NodeCyclesSharingAndDepth) {
    nlohmann::json box = embeddedBox();
    box["nodes"][1]["children"] = nlohmann::json::array({0});  // 0 -> 1 -> 0
    expectError(writeScratchJson("cycle.gltf", box), "node cycle");
    box = embeddedBox();
    box["nodes"][1]["children"] = nlohmann::json::array({1});  // a self-loop
    expectError(writeScratchJson("self.gltf", box), "node cycle");
    box = embeddedBox();
    box["scenes"][0]["nodes"] = nlohmann::json::array({0, 1});  // node 1 is also node 0's child
    expectError(writeScratchJson("two-parents.gltf", box), "has two parents");
    box = embeddedBox();
    box.erase("scenes");
    box.erase("scene");
    box["nodes"][1]["children"] = nlohmann::json::array({0});
    expectError(writeScratchJson("cycle-no-scene.gltf", box), "no root node");
    box = embeddedBox();
    nlohmann::json nodes = nlohmann::json::array();
    for (int i = 0; i < 2000; ++i) nodes.push_back({{"children", {i + 1}}});
    nodes.push_back({{"mesh", 0}});
    box["nodes"] = nodes;
    box["scenes"][0]["nodes"] = nlohmann::json::array({0});
    expectError(writeScratchJson("deep.gltf", box), "deeper than");
    box["nodes"][5]["children"] = nlohmann::json::array({4000});
    expectError(writeScratchJson("dangling.gltf", box), "node 4000 does not exist");
}

TEST(MalformedGltf, MissingImageIsAWarningAndAFallback) {
    std::string dir = scratchDir() + "/no-image";
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(assimpModel("BoxTextured-glTF/BoxTextured.gltf"), dir + "/BoxTextured.gltf",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(assimpModel("BoxTextured-glTF/BoxTextured0.bin"), dir + "/BoxTextured0.bin",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::remove(dir + "/CesiumLogoFlat.png");
    auto scene = loadGltfScene(dir + "/BoxTextured.gltf");
    ASSERT_TRUE(scene.ok()) << scene.message();
    EXPECT_EQ(scene->materials[0].baseColorTexture, -1);
    EXPECT_TRUE(scene->images.empty());
    bool warned = false;
    for (const std::string& w : scene->warnings) warned |= w.find("could not be loaded") != std::string::npos;
    EXPECT_TRUE(warned);
    // A corrupt image (not a PNG) behaves the same.
    std::vector<uint8_t> junk(100, 0x42);
    writeScratch("no-image/CesiumLogoFlat.png", junk);
    auto corrupt = loadGltfScene(dir + "/BoxTextured.gltf");
    ASSERT_TRUE(corrupt.ok()) << corrupt.message();
    EXPECT_EQ(corrupt->materials[0].baseColorTexture, -1);
}

// Deterministic byte flips over a real .glb: every result is a scene or an error naming the file.
TEST(MalformedGltf, ByteFlipsNeverCrash) {
    std::vector<uint8_t> original = readBytes(assimpModel("BoxTextured-glTF-Binary/BoxTextured.glb"));
    uint64_t state = 12345;
    auto next = [&]() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return uint32_t(state >> 33);
    };
    size_t errors = 0;
    // FACET_SCENE_FUZZ_ROUNDS raises the round count for a longer run (e.g. under AddressSanitizer).
    const char* roundsText = std::getenv("FACET_SCENE_FUZZ_ROUNDS");
    int rounds = roundsText ? std::max(1, std::atoi(roundsText)) : 300;
    for (int round = 0; round < rounds; ++round) {
        std::vector<uint8_t> bytes = original;
        // Most flips land in the JSON chunk (its first ~1.5 KB), where structure lives.
        for (int k = 0; k < 1 + round % 4; ++k) bytes[next() % std::min<size_t>(bytes.size(), 1600)] ^= uint8_t(1 + next() % 255);
        std::string path = writeScratch("flipped.glb", bytes);
        auto scene = loadGltfScene(path);
        if (!scene.ok()) {
            ++errors;
            ASSERT_EQ(scene.message().rfind(path + ": error: ", 0), 0u) << scene.message();
        } else {
            for (const Primitive& p : scene->primitives)
                for (uint32_t i : p.indices) ASSERT_LT(i, p.vertices.size());
        }
    }
    EXPECT_GT(errors, size_t(rounds) / 6);
}

// Structural mutations: integers anywhere in the document (indices, counts, offsets, strides, modes) replaced
// by boundary values. Every result is a consistent scene or an error naming the file.
TEST(MalformedGltf, ValueMutationsNeverCrash) {
    nlohmann::json original = embeddedBox();
    std::vector<nlohmann::json::json_pointer> numbers;
    std::function<void(const nlohmann::json&, const nlohmann::json::json_pointer&)> collect =
        [&](const nlohmann::json& v, const nlohmann::json::json_pointer& at) {
            if (v.is_number_integer()) numbers.push_back(at);
            if (v.is_object())
                for (auto it = v.begin(); it != v.end(); ++it) collect(it.value(), at / it.key());
            if (v.is_array())
                for (size_t i = 0; i < v.size(); ++i) collect(v[i], at / i);
        };
    collect(original, nlohmann::json::json_pointer());
    ASSERT_GT(numbers.size(), 30u);
    const uint64_t values[] = {0, 1, 2, 3, 4, 5, 6, 7, 23, 24, 35, 36, 255, 288, 576, 65535, 2147483647u, 4294967295u};
    uint64_t state = 777;
    auto next = [&]() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return uint32_t(state >> 33);
    };
    size_t errors = 0, loaded = 0;
    for (int round = 0; round < 400; ++round) {
        nlohmann::json doc = original;
        for (int k = 0; k < 1 + round % 3; ++k) doc[numbers[next() % numbers.size()]] = values[next() % std::size(values)];
        std::string path = writeScratchJson("mutated.gltf", doc);
        auto scene = loadGltfScene(path);
        if (!scene.ok()) {
            ++errors;
            ASSERT_EQ(scene.message().rfind(path + ": error: ", 0), 0u) << scene.message();
            continue;
        }
        ++loaded;
        for (const Primitive& p : scene->primitives) {
            ASSERT_LT(size_t(p.material), scene->materials.size());
            for (uint32_t i : p.indices) ASSERT_LT(i, p.vertices.size());
        }
        for (const DrawItem& d : scene->draws) ASSERT_LT(d.primitive, scene->primitives.size());
    }
    EXPECT_GT(errors, 50u);
    EXPECT_GT(loaded, 20u);  // harmless mutations (a sampler filter, a factor) still load
}

}  // namespace
}  // namespace facet::render
