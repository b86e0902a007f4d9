// The embedder interface the memory component sees: texts in, unit vectors out.
#pragma once

#include <string>
#include <vector>

#include "kecra/llm/chat_model.hpp"

namespace kecra::llm {

// The embeddings of a batch of texts, in the order of the input texts.
struct Embeddings {
  std::vector<std::vector<float>> vectors;  // one L2-normalised vector per input text
  TokenUsage usage;                         // prompt_tokens only; 0 for offline embedders
  double latency_s = 0.0;                   // wall time of this call, s
  bool from_cache = false;
};

// An embedding model. Implementations are safe to call from several threads at once.
class Embedder {
 public:
  virtual ~Embedder() = default;
  // Embeds every text of `texts` (in order). Throws LlmError when the call fails.
  virtual Embeddings Embed(const std::vector<std::string>& texts) = 0;
  // Identifies the model and every setting that changes its vectors, e.g.
  // "text-embedding-3-small" or "offline-ngram-v1/512"; part of the cache key.
  virtual std::string ModelId() const = 0;
  // Length of the vectors, or 0 when it is only known after the first call.
  virtual int Dimension() const = 0;

  // Embeds one text.
  std::vector<float> EmbedOne(const std::string& text);
};

// Cosine similarity of two vectors of the same length (in [-1, 1]; 0 when one is all zeros).
// Throws InputError when the lengths differ.
double CosineSimilarity(const std::vector<float>& a, const std::vector<float>& b);

// Scales `vector` to unit L2 norm in place (left as is when it is all zeros).
void NormalizeL2(std::vector<float>& vector);

}  // namespace kecra::llm
