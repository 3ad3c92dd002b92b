// Host C++ mirrors: for some shapes, the struct a C++ user would write for the same data (std140: alignas(16)
// on structs, explicit padding, 16-byte array elements; std430: plain C++ layout), whose offsetof and sizeof
// must equal what reflection reports. If these agree and the drivers agree with reflection, an application's
// memcpy of its struct is what the shader reads.
#include <gtest/gtest.h>

#include <cstddef>

#include "ReflectedBuffers.h"
#include "ShapeCorpus.h"

namespace facet::layoutdriver {
namespace {

// These are offsetof uses on standard-layout structs only; GCC accepts constant array indices in the designator.
namespace mirror {

struct alignas(16) ScalarsFloat {
    float a, b, c, d, e;
};

struct alignas(16) Vec3ThenScalar {
    float a[3];
    float b;  // fits in a's 16-byte row
    float c[3];
    float pad0;  // d is 8-aligned
    float d[2];
    float pad1[2];  // e starts a new row
    float e[3];
};

struct alignas(16) ScalarThenVec3 {
    float a;
    float pad[3];
    float b[3];
    float c;
};

struct alignas(16) PaddedFloat {
    float v;
};  // a std140 array element
struct alignas(16) ScalarArrayStd140 {
    PaddedFloat x[4];
    float y;
};

struct ScalarArrayStd430 {
    float x[4];
    float y;
};

struct alignas(16) PointLightRow {
    float position[3];
    float radius;
    float color[3];
    float intensity;
};
struct alignas(16) PointLightShape {
    PointLightRow light;
    float ambient[3];
};

struct alignas(16) Light {
    float position[3];
    float radius;
};
struct alignas(16) StructArray {
    Light lights[3];
    int count;
};

struct alignas(16) Inner140 {
    float a;
};
struct alignas(16) NestedStd140 {
    float x;
    Inner140 i;
    float y;
};

struct Inner430 {
    float a;
};
struct NestedStd430 {
    float x;
    Inner430 i;
    float y;
};

struct alignas(16) Matrix4x4 {
    float a;
    float pad[3];
    float m[4][4];  // row-major: m[r][c] as the shader indexes it
    float b;
};

struct alignas(16) Matrix3x4 {
    float a;
    float pad[3];
    float m[3][4];
    float b;
};

struct alignas(16) PairFloat3Float {
    float first[3];
    float second;
};

struct alignas(16) ArrayLight {
    float position[3];
    float pad;
    float color[3];
};
struct alignas(16) LightArray4 {
    int count;
    ArrayLight lights[4];
};

struct alignas(16) MatricesStd430 {
    float m[2][2];  // float2x2: rows 8 bytes apart in std430
    float n[2][4];  // float2x3: float3 rows, 16 bytes apart
    float p[3][2];  // float3x2: float2 rows, 8 bytes apart
    float c;
};

struct alignas(16) ColumnMajor3x4 {
    float a;
    float pad[3];
    float m[4][4];  // column_major float3x4: 4 columns of float3, each padded to 16 bytes in std140
    float b;
};

}  // namespace mirror

struct MirrorCase {
    const char* shape;
    size_t size;
    std::vector<std::pair<const char*, size_t>> offsets;
};

#define AT(type, path, member) \
    { path, offsetof(mirror::type, member) }

const std::vector<MirrorCase>& mirrorCases() {
    static const std::vector<MirrorCase> cases = {
        {"scalars-float",
         sizeof(mirror::ScalarsFloat),
         {AT(ScalarsFloat, "a", a), AT(ScalarsFloat, "b", b), AT(ScalarsFloat, "c", c), AT(ScalarsFloat, "d", d),
          AT(ScalarsFloat, "e", e)}},
        {"vec3-then-scalar",
         sizeof(mirror::Vec3ThenScalar),
         {AT(Vec3ThenScalar, "a", a), AT(Vec3ThenScalar, "b", b), AT(Vec3ThenScalar, "c", c),
          AT(Vec3ThenScalar, "d", d), AT(Vec3ThenScalar, "e", e)}},
        {"scalar-then-vec3",
         sizeof(mirror::ScalarThenVec3),
         {AT(ScalarThenVec3, "a", a), AT(ScalarThenVec3, "b", b), AT(ScalarThenVec3, "c", c)}},
        {"scalar-array-std140",
         sizeof(mirror::ScalarArrayStd140),
         {AT(ScalarArrayStd140, "x", x), AT(ScalarArrayStd140, "x[1]", x[1]), AT(ScalarArrayStd140, "x[3]", x[3]),
          AT(ScalarArrayStd140, "y", y)}},
        {"scalar-array-std430",
         sizeof(mirror::ScalarArrayStd430),
         {AT(ScalarArrayStd430, "x", x), AT(ScalarArrayStd430, "x[1]", x[1]), AT(ScalarArrayStd430, "x[3]", x[3]),
          AT(ScalarArrayStd430, "y", y)}},
        {"point-light",
         sizeof(mirror::PointLightShape),
         {AT(PointLightShape, "light", light), AT(PointLightShape, "light.position", light.position),
          AT(PointLightShape, "light.radius", light.radius), AT(PointLightShape, "light.color", light.color),
          AT(PointLightShape, "light.intensity", light.intensity), AT(PointLightShape, "ambient", ambient)}},
        {"struct-array",
         sizeof(mirror::StructArray),
         {AT(StructArray, "lights", lights), AT(StructArray, "lights[1]", lights[1]),
          AT(StructArray, "lights[2].radius", lights[2].radius), AT(StructArray, "count", count)}},
        {"nested-struct",
         sizeof(mirror::NestedStd140),
         {AT(NestedStd140, "x", x), AT(NestedStd140, "i", i), AT(NestedStd140, "i.a", i.a), AT(NestedStd140, "y", y)}},
        {"nested-struct-std430",
         sizeof(mirror::NestedStd430),
         {AT(NestedStd430, "x", x), AT(NestedStd430, "i", i), AT(NestedStd430, "i.a", i.a), AT(NestedStd430, "y", y)}},
        {"matrix-float4x4",
         sizeof(mirror::Matrix4x4),
         {AT(Matrix4x4, "a", a), AT(Matrix4x4, "m", m), AT(Matrix4x4, "b", b)}},
        {"matrix-float3x4",
         sizeof(mirror::Matrix3x4),
         {AT(Matrix3x4, "a", a), AT(Matrix3x4, "m", m), AT(Matrix3x4, "b", b)}},
        {"generic-pair",
         sizeof(mirror::PairFloat3Float),
         {AT(PairFloat3Float, "first", first), AT(PairFloat3Float, "second", second)}},
        {"generic-light-array",
         sizeof(mirror::LightArray4),
         {AT(LightArray4, "count", count), AT(LightArray4, "lights", lights), AT(LightArray4, "lights[1]", lights[1]),
          AT(LightArray4, "lights[3].color", lights[3].color)}},
        {"matrix-column-major-float3x4",
         sizeof(mirror::ColumnMajor3x4),
         {AT(ColumnMajor3x4, "a", a), AT(ColumnMajor3x4, "m", m), AT(ColumnMajor3x4, "b", b)}},
        {"matrices-std430",
         sizeof(mirror::MatricesStd430),
         {AT(MatricesStd430, "m", m), AT(MatricesStd430, "n", n), AT(MatricesStd430, "p", p),
          AT(MatricesStd430, "c", c)}},
    };
    return cases;
}

#undef AT

class MirrorStruct : public ::testing::TestWithParam<MirrorCase> {};

TEST_P(MirrorStruct, OffsetsAndSizeEqualReflection) {
    const MirrorCase& mirror = GetParam();
    const Shape& shape = shapeNamed(mirror.shape);
    compiler::Session session(shapeSessionDesc());
    Result<CompiledShape> compiled = compileShape(session, shape, compiler::Target::GlslOpenGL);
    ASSERT_TRUE(compiled.ok()) << compiled.message();
    ASSERT_EQ(compiled.value().buffers.size(), 1u) << compiled.value().blocks;
    const ReflectedBuffer& buffer = compiled.value().buffers[0];
    EXPECT_EQ(buffer.size, mirror.size) << "shape " << mirror.shape << ", " << buffer.label
                                        << ": reflected size vs C++ sizeof";
    for (const auto& [path, offset] : mirror.offsets) {
        const compiler::layout::UniformField* field = nullptr;
        for (const compiler::layout::UniformField& f : buffer.fields)
            if (f.path == path) field = &f;
        ASSERT_NE(field, nullptr) << "shape " << mirror.shape << ": reflection has no path '" << path << "'";
        EXPECT_EQ(field->offset, offset) << "shape " << mirror.shape << ", path '" << path
                                         << "': reflected offset vs C++ offsetof";
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, MirrorStruct, ::testing::ValuesIn(mirrorCases()),
                         [](const ::testing::TestParamInfo<MirrorCase>& info) {
                             std::string name = info.param.shape;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

TEST(MirrorStructCorpus, AtLeastTenShapesHaveMirrors) { EXPECT_GE(mirrorCases().size(), 10u); }

}  // namespace
}  // namespace facet::layoutdriver
