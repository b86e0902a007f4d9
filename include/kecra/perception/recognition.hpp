// Recognition by text query, the paper's Eq. (1): cosine similarity between each query's text
// feature and each candidate's image feature, softmax over the candidates, a match when
// Score > 0.2 and the similarity clears an absolute floor (so an absent object matches nothing).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kecra/perception/encoders.hpp"

namespace kecra::perception {

struct RecognitionOptions {
  double min_score = 0.2;          // the paper's threshold on Score(i)
  double min_similarity = 0.62;    // absolute cosine floor (a colour-less query peaks at 0.707)
  double temperature = 0.05;       // softmax over cosine / temperature (CLIP's logit scale ≈ 1/τ)
};

// The outcome for one query.
struct QueryMatch {
  std::string query;       // normalised query text
  bool understood = false; // the text encoder knew at least one of its words
  int candidate = -1;      // index of the matched candidate, or -1 when none
  double score = 0.0;      // Score(i) of Eq. (1) of the matched (or best) candidate
  double similarity = 0.0; // cosine of the matched (or best) candidate
  std::string message;     // why nothing matched, or ""
};

// Splits "red cube, purple cube; beer can" on commas and semicolons into normalised names,
// dropping empty ones and duplicates (first occurrence kept).
std::vector<std::string> ParseQueryList(std::string_view text);

// Matches queries to candidates: each query takes at most one candidate and each candidate serves
// at most one query, assigned greedily by descending similarity. Results are in query order.
std::vector<QueryMatch> Recognise(const std::vector<std::string>& queries,
                                  const std::vector<FeatureVector>& candidate_features,
                                  const TextEncoder& text_encoder,
                                  const RecognitionOptions& options = {});

}  // namespace kecra::perception
