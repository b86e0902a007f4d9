#include "kecra/llm/embedder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kecra/core/error.hpp"

namespace kecra::llm {
namespace {

TEST(CosineSimilarityTest, KnownValues) {
  EXPECT_DOUBLE_EQ(CosineSimilarity({1, 0}, {1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(CosineSimilarity({1, 0}, {0, 2}), 0.0);
  EXPECT_DOUBLE_EQ(CosineSimilarity({1, 1}, {-2, -2}), -1.0);
  EXPECT_NEAR(CosineSimilarity({1, 0}, {1, 1}), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(CosineSimilarity({0, 0}, {1, 1}), 0.0);
  EXPECT_THROW(CosineSimilarity({1, 0}, {1, 0, 0}), InputError);
}

TEST(CosineSimilarityTest, NormalizeL2MakesUnitVectors) {
  std::vector<float> v = {3, 4};
  NormalizeL2(v);
  EXPECT_FLOAT_EQ(v[0], 0.6f);
  EXPECT_FLOAT_EQ(v[1], 0.8f);
  std::vector<float> zeros = {0, 0};
  NormalizeL2(zeros);
  EXPECT_EQ(zeros, (std::vector<float>{0, 0}));
}

}  // namespace
}  // namespace kecra::llm
