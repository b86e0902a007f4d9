// The offline embedder (the default): signed feature hashing of words, word pairs and character
// n-grams into a fixed dimension, L2-normalised. Needs no network, and gives the same vector for
// the same text on every run, machine and compiler (kecra::StableHash, no std::hash, fixed
// arithmetic order).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kecra/llm/embedder.hpp"

namespace kecra::llm {

// Feature weights and sizes of the offline embedder. Changing any value changes ModelId().
struct OfflineEmbedderOptions {
  int dimension = 512;             // vector length, >= 8
  double word_weight = 1.0;        // per word (sub-linear in its count: 1 + ln(count))
  double stop_word_weight = 0.2;   // factor for "the", "a", "to", ... (kept: "on" vs "to" matters)
  double bigram_weight = 0.5;      // per pair of consecutive words
  double char_ngram_weight = 0.35;  // per character n-gram, spread over the word's n-grams
  int min_char_ngram = 3;
  int max_char_ngram = 5;

  // Throws InputError naming the field when a value is out of range.
  void Validate() const;
};

// Lower-cases ASCII letters and splits at every byte that is not an ASCII letter or digit (bytes
// of multi-byte UTF-8 characters count as letters).
std::vector<std::string> TokenizeForEmbedding(std::string_view text);

// Hashed n-gram embedder.
class OfflineEmbedder final : public Embedder {
 public:
  // Version of the feature scheme; part of ModelId(), bump on any change to the vectors.
  static constexpr int kVersion = 1;

  // Validates `options` (throws InputError).
  explicit OfflineEmbedder(OfflineEmbedderOptions options = {});

  Embeddings Embed(const std::vector<std::string>& texts) override;
  // "offline-ngram-v1/512" for the default options (with a hash suffix for non-default weights).
  std::string ModelId() const override;
  int Dimension() const override { return options_.dimension; }

  // The unit vector of one text (all zeros for a text without letters or digits).
  std::vector<float> Vector(std::string_view text) const;

 private:
  OfflineEmbedderOptions options_;
};

}  // namespace kecra::llm
