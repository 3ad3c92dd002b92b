// Type IDs (dense, stable, by type identity) and the variant cache (find / findOrCreate, failed factories not
// cached, pointers stable while the table grows, many keys).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "facet/compiler/Session.h"
#include "facet/rhi/reflect/TypeIds.h"
#include "facet/rhi/reflect/VariantCache.h"

namespace facet::test {
namespace {

using namespace rhi::reflect;

TEST(TypeIdRegistry, DenseStableIdsByTypeIdentity) {
    compiler::Session session;
    auto module = session.loadModuleFromSource("ids.slang", R"(
struct A { float x; };
struct B<T> { T t; };
)");
    ASSERT_TRUE(module.ok()) << module.message();
    auto a = session.findType(*module.value(), "A");
    auto bA = session.findType(*module.value(), "B<A>");
    auto bA2 = session.findType(*module.value(), "B< A >");  // spelt differently, the same interned type
    auto f4 = session.findType(*module.value(), "float4");
    ASSERT_TRUE(a.ok() && bA.ok() && bA2.ok() && f4.ok());

    TypeIdRegistry ids;
    EXPECT_EQ(ids.size(), 0u);
    EXPECT_EQ(ids.find(a.value()), TypeIdRegistry::kInvalid);
    EXPECT_EQ(ids.idOf(a.value()), 0u);
    EXPECT_EQ(ids.idOf(bA.value()), 1u);
    EXPECT_EQ(ids.idOf(bA2.value()), 1u);
    EXPECT_EQ(ids.idOf(f4.value()), 2u);
    EXPECT_EQ(ids.idOf(a.value()), 0u);
    EXPECT_EQ(ids.size(), 3u);
    EXPECT_EQ(ids.find(bA.value()), 1u);
    EXPECT_EQ(ids.idOf(compiler::TypeRef{}), TypeIdRegistry::kInvalid);
    EXPECT_EQ(ids.size(), 3u);

    EXPECT_EQ(ids.nameOf(0), "A");
    EXPECT_EQ(ids.nameOf(1), bA.value().name());
    EXPECT_EQ(ids.nameOf(2), "float4");
    EXPECT_EQ(ids.nameOf(7), "<invalid type id 7>");
    auto back = ids.typeOf(1);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value().type, bA.value().type);
    EXPECT_FALSE(ids.typeOf(3).ok());
    EXPECT_NE(ids.typeOf(3).message().find("type id 3"), std::string::npos);
}

TEST(VariantKey, EqualityHashAndOverflow) {
    VariantKey a{1, 2}, b{1, 2}, c{2, 1}, d{1, 2, 0};
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.hash(), b.hash());
    EXPECT_FALSE(a == c);
    EXPECT_FALSE(a == d);  // the length is part of the key
    EXPECT_NE(a.hash(), d.hash());
    EXPECT_EQ(a.toString(), "(1, 2)");
    VariantKey tooLong{1, 2, 3, 4, 5};
    EXPECT_FALSE(tooLong.valid());
    EXPECT_TRUE(VariantKey({1, 2, 3, 4}).valid());
}

TEST(VariantCache, FindOrCreateCallsTheFactoryOnce) {
    VariantCache<std::string> cache;
    int calls = 0;
    auto make = [&](const VariantKey& key) -> Result<std::string> {
        ++calls;
        return "pipeline" + key.toString();
    };
    EXPECT_EQ(cache.find({0, 1}), nullptr);
    auto first = cache.findOrCreate({0, 1}, make);
    ASSERT_TRUE(first.ok()) << first.message();
    EXPECT_EQ(*first.value(), "pipeline(0, 1)");
    auto again = cache.findOrCreate({0, 1}, make);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again.value(), first.value());
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(cache.find({0, 1}), first.value());
    EXPECT_EQ(cache.find({1, 0}), nullptr);
    EXPECT_EQ(cache.size(), 1u);
    EXPECT_EQ(cache.hits(), 2u);    // the second findOrCreate and the find
    EXPECT_EQ(cache.misses(), 3u);  // the first find, the first findOrCreate, find({1, 0})
    // A factory without arguments works too.
    auto noArgs = cache.findOrCreate({5}, [] { return Result<std::string>(std::string("five")); });
    ASSERT_TRUE(noArgs.ok());
    EXPECT_EQ(*noArgs.value(), "five");
}

TEST(VariantCache, FailedFactoryIsReportedAndNotCached) {
    VariantCache<int> cache;
    int calls = 0;
    auto failing = [&]() -> Result<int> {
        ++calls;
        return makeError("E0301: undeclared identifier 'foo'");
    };
    auto r = cache.findOrCreate({3, 4}, failing);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.message(), "variant (3, 4): E0301: undeclared identifier 'foo'");
    EXPECT_EQ(cache.find({3, 4}), nullptr);
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_FALSE(cache.findOrCreate({3, 4}, failing).ok());
    EXPECT_EQ(calls, 2);  // tried again: a failure is never a cached success
    EXPECT_EQ(cache.failures(), 2u);
    auto fixed = cache.findOrCreate({3, 4}, [] { return Result<int>(42); });
    ASSERT_TRUE(fixed.ok());
    EXPECT_EQ(*fixed.value(), 42);
    auto overlong = cache.findOrCreate({1, 2, 3, 4, 5}, [] { return Result<int>(1); });
    ASSERT_FALSE(overlong.ok());
    EXPECT_NE(overlong.message().find("more than 4 type IDs"), std::string::npos) << overlong.message();
}

TEST(VariantCache, TenThousandKeysKeepTheirValuesAndPointers) {
    VariantCache<std::unique_ptr<int>, 3> cache;  // a move-only value
    using Key = VariantCache<std::unique_ptr<int>, 3>::Key;
    std::vector<const std::unique_ptr<int>*> pointers;
    for (uint32_t i = 0; i < 10000; ++i) {
        Key key{i % 17, i / 17, i % 3};
        auto r = cache.findOrCreate(key, [&] { return Result<std::unique_ptr<int>>(std::make_unique<int>(int(i))); });
        ASSERT_TRUE(r.ok()) << r.message();
        pointers.push_back(r.value());
    }
    EXPECT_EQ(cache.size(), 10000u);
    for (uint32_t i = 0; i < 10000; ++i) {
        Key key{i % 17, i / 17, i % 3};
        const std::unique_ptr<int>* found = cache.find(key);
        ASSERT_NE(found, nullptr) << key.toString();
        EXPECT_EQ(found, pointers[i]) << "the value moved while the table grew";
        EXPECT_EQ(**found, int(i));
    }
    EXPECT_EQ(cache.find(Key{16, 10000, 0}), nullptr);
    size_t visited = 0;
    cache.forEach([&](const Key&, const std::unique_ptr<int>&) { ++visited; });
    EXPECT_EQ(visited, 10000u);
}

TEST(VariantCache, FactoryMayUseTheCache) {
    VariantCache<int> cache;
    auto outer = cache.findOrCreate({1}, [&]() -> Result<int> {
        for (uint32_t i = 10; i < 100; ++i)  // grows the table while the outer call is in progress
            if (!cache.findOrCreate({i}, [i] { return Result<int>(int(i)); }).ok()) return makeError("inner failed");
        return 1;
    });
    ASSERT_TRUE(outer.ok()) << outer.message();
    EXPECT_EQ(*outer.value(), 1);
    EXPECT_EQ(cache.size(), 91u);
    EXPECT_EQ(*cache.find({42}), 42);
}

}  // namespace
}  // namespace facet::test
