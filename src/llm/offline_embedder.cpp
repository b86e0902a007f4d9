#include "kecra/llm/offline_embedder.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "kecra/core/error.hpp"
#include "kecra/core/stable_hash.hpp"

namespace kecra::llm {
namespace {

// Words that carry little meaning in instructions; down-weighted, not dropped.
constexpr std::array<std::string_view, 14> kStopWords = {
    "a", "an", "and", "it", "its", "of", "please", "the", "then", "this", "that", "is", "be", "can"};

bool IsStopWord(std::string_view word) {
  for (std::string_view stop : kStopWords) {
    if (word == stop) return true;
  }
  return false;
}

bool IsWordByte(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c >= 0x80;
}

// Adds `weight` times the signed hash feature of `feature` (kind-prefixed) to `sums`.
void AddFeature(std::string_view kind, std::string_view feature, double weight,
                std::vector<double>& sums) {
  std::string text;
  text.reserve(kind.size() + feature.size());
  text.append(kind).append(feature);
  const std::uint64_t hash = HashCombine(StableHash(text), 0x6f66666c696e65ULL);
  const std::size_t index = static_cast<std::size_t>(hash % sums.size());
  const double sign = (hash >> 63) != 0 ? -1.0 : 1.0;
  sums[index] += sign * weight;
}

double CountWeight(int count) { return 1.0 + std::log(static_cast<double>(count)); }

}  // namespace

void OfflineEmbedderOptions::Validate() const {
  if (dimension < 8) {
    throw InputError("offline embedder: dimension " + std::to_string(dimension) + " must be >= 8");
  }
  if (min_char_ngram < 1 || max_char_ngram < min_char_ngram) {
    throw InputError("offline embedder: character n-gram sizes " + std::to_string(min_char_ngram) +
                     ".." + std::to_string(max_char_ngram) + " are not a range of sizes >= 1");
  }
  for (double weight : {word_weight, stop_word_weight, bigram_weight, char_ngram_weight}) {
    if (!(std::isfinite(weight) && weight >= 0.0)) {
      throw InputError("offline embedder: weight " + std::to_string(weight) +
                       " must be finite and >= 0");
    }
  }
}

std::vector<std::string> TokenizeForEmbedding(std::string_view text) {
  std::vector<std::string> tokens;
  std::string current;
  for (char raw : text) {
    const auto c = static_cast<unsigned char>(raw);
    if (IsWordByte(c)) {
      current.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : raw);
    } else if (!current.empty()) {
      tokens.push_back(std::move(current));
      current.clear();
    }
  }
  if (!current.empty()) tokens.push_back(std::move(current));
  return tokens;
}

OfflineEmbedder::OfflineEmbedder(OfflineEmbedderOptions options) : options_(options) {
  options_.Validate();
}

std::string OfflineEmbedder::ModelId() const {
  std::string id = "offline-ngram-v" + std::to_string(kVersion) + "/" + std::to_string(options_.dimension);
  const OfflineEmbedderOptions defaults;
  const bool is_default = options_.word_weight == defaults.word_weight &&
                          options_.stop_word_weight == defaults.stop_word_weight &&
                          options_.bigram_weight == defaults.bigram_weight &&
                          options_.char_ngram_weight == defaults.char_ngram_weight &&
                          options_.min_char_ngram == defaults.min_char_ngram &&
                          options_.max_char_ngram == defaults.max_char_ngram;
  if (!is_default) {
    char settings[160];
    std::snprintf(settings, sizeof settings, "%.17g,%.17g,%.17g,%.17g,%d,%d", options_.word_weight,
                  options_.stop_word_weight, options_.bigram_weight, options_.char_ngram_weight,
                  options_.min_char_ngram, options_.max_char_ngram);
    char suffix[24];
    std::snprintf(suffix, sizeof suffix, "-%016llx",
                  static_cast<unsigned long long>(StableHash(settings)));
    id += suffix;
  }
  return id;
}

std::vector<float> OfflineEmbedder::Vector(std::string_view text) const {
  const std::vector<std::string> tokens = TokenizeForEmbedding(text);
  std::map<std::string, int> word_counts;
  std::map<std::string, int> bigram_counts;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    ++word_counts[tokens[i]];
    if (i + 1 < tokens.size()) ++bigram_counts[tokens[i] + " " + tokens[i + 1]];
  }
  std::vector<double> sums(static_cast<std::size_t>(options_.dimension), 0.0);
  for (const auto& [word, count] : word_counts) {
    const double stop_factor = IsStopWord(word) ? options_.stop_word_weight : 1.0;
    const double weight = CountWeight(count) * stop_factor;
    AddFeature("w:", word, options_.word_weight * weight, sums);
    // Character n-grams of the word with boundary marks, weights spread over the word's n-grams
    // so that long words do not outweigh short ones.
    const std::string padded = "<" + word + ">";
    std::vector<std::string> grams;
    for (int n = options_.min_char_ngram; n <= options_.max_char_ngram; ++n) {
      const auto size = static_cast<std::size_t>(n);
      if (padded.size() < size) break;
      for (std::size_t at = 0; at + size <= padded.size(); ++at) grams.push_back(padded.substr(at, size));
    }
    if (grams.empty()) continue;
    const double gram_weight =
        options_.char_ngram_weight * weight / std::sqrt(static_cast<double>(grams.size()));
    for (const std::string& gram : grams) AddFeature("c:", gram, gram_weight, sums);
  }
  for (const auto& [bigram, count] : bigram_counts) {
    AddFeature("b:", bigram, options_.bigram_weight * CountWeight(count), sums);
  }
  double norm_squared = 0.0;
  for (double value : sums) norm_squared += value * value;
  std::vector<float> vector(sums.size(), 0.0f);
  if (norm_squared == 0.0) return vector;
  const double inverse = 1.0 / std::sqrt(norm_squared);
  for (std::size_t i = 0; i < sums.size(); ++i) vector[i] = static_cast<float>(sums[i] * inverse);
  return vector;
}

Embeddings OfflineEmbedder::Embed(const std::vector<std::string>& texts) {
  Embeddings result;
  result.vectors.reserve(texts.size());
  for (const std::string& text : texts) result.vectors.push_back(Vector(text));
  return result;
}

}  // namespace kecra::llm
