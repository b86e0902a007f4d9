#include "kecra/llm/offline_embedder.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "kecra/core/error.hpp"
#include "kecra/core/stable_hash.hpp"

namespace kecra::llm {
namespace {

double Norm(const std::vector<float>& v) {
  double sum = 0;
  for (float x : v) sum += double{x} * double{x};
  return std::sqrt(sum);
}

// FNV-1a of the vector's bytes: a fingerprint to compare across processes and machines.
std::uint64_t Fingerprint(const std::vector<float>& v) {
  return StableHash(std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float)));
}

// Runs `command` and returns what it printed on stdout.
std::string Capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return "";
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) output.append(buffer.data(), n);
  return output;
}

TEST(OfflineEmbedderTest, AParaphraseIsCloserThanAnotherInstruction) {
  OfflineEmbedder embedder;
  const auto query = embedder.Vector("move the red cube onto the purple cube");
  const auto paraphrase = embedder.Vector("put the red block on the purple one");
  const auto other = embedder.Vector("hand the green cube to the left arm");
  const double close = CosineSimilarity(query, paraphrase);
  const double far = CosineSimilarity(query, other);
  EXPECT_GT(close, far) << "paraphrase " << close << ", other instruction " << far;
}

TEST(OfflineEmbedderTest, VectorsAreUnitLengthWithTheConfiguredDimension) {
  OfflineEmbedder embedder;
  EXPECT_EQ(embedder.Dimension(), 512);
  EXPECT_EQ(embedder.ModelId(), "offline-ngram-v1/512");
  const Embeddings result = embedder.Embed({"Stack the blue cube on the red cube.", "x", "  ?! "});
  ASSERT_EQ(result.vectors.size(), 3u);
  EXPECT_EQ(result.vectors[0].size(), 512u);
  EXPECT_NEAR(Norm(result.vectors[0]), 1.0, 1e-6);
  EXPECT_NEAR(Norm(result.vectors[1]), 1.0, 1e-6);
  EXPECT_EQ(Norm(result.vectors[2]), 0.0);  // nothing to embed
  EXPECT_NEAR(CosineSimilarity(embedder.Vector("Red CUBE"), embedder.Vector("red cube")), 1.0, 1e-9);

  OfflineEmbedderOptions options;
  options.dimension = 64;
  options.bigram_weight = 0.0;
  OfflineEmbedder small(options);
  EXPECT_EQ(small.Vector("red cube").size(), 64u);
  EXPECT_NE(small.ModelId(), "offline-ngram-v1/64");  // non-default weights are part of the id
  options.dimension = 2;
  EXPECT_THROW(OfflineEmbedder{options}, InputError);
}

TEST(OfflineEmbedderTest, TokenizationLowerCasesAndSplitsAtPunctuation) {
  EXPECT_EQ(TokenizeForEmbedding("Put the RED cube, then: x2!"),
            (std::vector<std::string>{"put", "the", "red", "cube", "then", "x2"}));
  EXPECT_TRUE(TokenizeForEmbedding(" .,;").empty());
}

TEST(OfflineEmbedderTest, TheSameVectorsInTwoProcesses) {
  const std::string command = std::string("'") + KECRA_LLM_EMBED_PROBE +
                              "' 'move the red cube onto the purple cube' 'hand the green cube to the left arm'";
  const std::string first = Capture(command);
  const std::string second = Capture(command);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first, second);
  // And the same as in this process.
  OfflineEmbedder embedder;
  std::string expected = embedder.ModelId() + "\n";
  for (const char* text : {"move the red cube onto the purple cube", "hand the green cube to the left arm"}) {
    for (float value : embedder.Vector(text)) {
      std::uint32_t bits = 0;
      std::memcpy(&bits, &value, sizeof bits);
      char hex[9];
      std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(bits));
      expected += hex;
    }
    expected += "\n";
  }
  EXPECT_EQ(first, expected);
}

TEST(OfflineEmbedderTest, VectorsMatchTheRecordedFingerprint) {
  // A change here changes every stored embedding: bump OfflineEmbedder::kVersion with it.
  OfflineEmbedder embedder;
  EXPECT_EQ(Fingerprint(embedder.Vector("move the red cube onto the purple cube")),
            0x19f1cb9e1a9f144bULL);
}

}  // namespace
}  // namespace kecra::llm
