#include "kecra/llm/embedder.hpp"

#include <cmath>
#include <string>

#include "kecra/core/error.hpp"

namespace kecra::llm {

std::vector<float> Embedder::EmbedOne(const std::string& text) {
  Embeddings result = Embed({text});
  return std::move(result.vectors.at(0));
}

double CosineSimilarity(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) {
    throw InputError("cosine similarity of vectors of different lengths (" +
                     std::to_string(a.size()) + " and " + std::to_string(b.size()) + ")");
  }
  double dot = 0.0, norm_a = 0.0, norm_b = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    dot += double{a[i]} * double{b[i]};
    norm_a += double{a[i]} * double{a[i]};
    norm_b += double{b[i]} * double{b[i]};
  }
  if (norm_a == 0.0 || norm_b == 0.0) return 0.0;
  return dot / (std::sqrt(norm_a) * std::sqrt(norm_b));
}

void NormalizeL2(std::vector<float>& vector) {
  double sum = 0.0;
  for (float v : vector) sum += double{v} * double{v};
  if (sum == 0.0) return;
  const double inverse = 1.0 / std::sqrt(sum);
  for (float& v : vector) v = static_cast<float>(double{v} * inverse);
}

}  // namespace kecra::llm
