#include "kecra/core/stable_hash.hpp"

#include <gtest/gtest.h>

namespace kecra {
namespace {

TEST(StableHashTest, MatchesPublishedFnv1aValues) {
  EXPECT_EQ(StableHash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(StableHash("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(StableHash("foobar"), 0x85944171f73967e8ULL);
}

TEST(StableHashTest, SeedForDependsOnBaseAndLabel) {
  EXPECT_EQ(SeedFor(7, "layout/3"), SeedFor(7, "layout/3"));
  EXPECT_NE(SeedFor(7, "layout/3"), SeedFor(8, "layout/3"));
  EXPECT_NE(SeedFor(7, "layout/3"), SeedFor(7, "layout/4"));
  EXPECT_NE(HashCombine(1, 2), HashCombine(2, 1));
}

}  // namespace
}  // namespace kecra
