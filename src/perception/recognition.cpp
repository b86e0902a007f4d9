#include "kecra/perception/recognition.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "kecra/core/log.hpp"

namespace kecra::perception {

std::vector<std::string> ParseQueryList(std::string_view text) {
  std::vector<std::string> out;
  std::string current;
  auto flush = [&] {
    std::string name = NormaliseName(current);
    if (!name.empty() && std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    current.clear();
  };
  for (char c : text) {
    if (c == ',' || c == ';') {
      flush();
    } else {
      current.push_back(c);
    }
  }
  flush();
  return out;
}

std::vector<QueryMatch> Recognise(const std::vector<std::string>& queries,
                                  const std::vector<FeatureVector>& candidate_features,
                                  const TextEncoder& text_encoder, const RecognitionOptions& options) {
  const size_t nq = queries.size(), nc = candidate_features.size();
  std::vector<QueryMatch> matches(nq);
  std::vector<std::vector<double>> sim(nq, std::vector<double>(nc, 0.0));
  std::vector<std::vector<double>> score(nq, std::vector<double>(nc, 0.0));
  struct Pair {
    double similarity;
    size_t query, candidate;
  };
  std::vector<Pair> pairs;
  for (size_t q = 0; q < nq; ++q) {
    QueryMatch& match = matches[q];
    match.query = NormaliseName(queries[q]);
    std::string why;
    const std::optional<FeatureVector> text = text_encoder.Encode(match.query, &why);
    if (!text) {
      match.message = why;
      continue;
    }
    match.understood = true;
    if (nc == 0) {
      match.message = "no object candidates in the frame";
      continue;
    }
    // Eq. (1): softmax over the candidates of the cosine similarities (scaled by 1/temperature).
    double max_logit = -1e300;
    for (size_t c = 0; c < nc; ++c) {
      sim[q][c] = CosineSimilarity(*text, candidate_features[c]);
      max_logit = std::max(max_logit, sim[q][c] / options.temperature);
    }
    double denom = 0.0;
    for (size_t c = 0; c < nc; ++c) denom += std::exp(sim[q][c] / options.temperature - max_logit);
    size_t best = 0;
    for (size_t c = 0; c < nc; ++c) {
      score[q][c] = std::exp(sim[q][c] / options.temperature - max_logit) / denom;
      if (sim[q][c] > sim[q][best]) best = c;
      pairs.push_back({sim[q][c], q, c});
      Log().debug("perception: query '{}' candidate {}: similarity {:.3f}, score {:.3f}", match.query, c,
                  sim[q][c], score[q][c]);
    }
    match.similarity = sim[q][best];
    match.score = score[q][best];
  }
  // Greedy one-to-one assignment by descending similarity (ties: query order, then candidate order).
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.similarity > b.similarity; });
  std::vector<bool> taken(nc, false);
  for (const Pair& p : pairs) {
    QueryMatch& match = matches[p.query];
    if (match.candidate >= 0 || taken[p.candidate]) continue;
    if (p.similarity < options.min_similarity || score[p.query][p.candidate] <= options.min_score) continue;
    match.candidate = static_cast<int>(p.candidate);
    match.similarity = p.similarity;
    match.score = score[p.query][p.candidate];
    taken[p.candidate] = true;
  }
  for (QueryMatch& match : matches) {
    if (!match.understood || match.candidate >= 0 || nc == 0) continue;
    std::ostringstream msg;
    msg.setf(std::ios::fixed);
    msg.precision(3);
    msg << "no candidate matches '" << match.query << "' (best similarity " << match.similarity << ", floor "
        << options.min_similarity << "; score " << match.score << ", threshold " << options.min_score << ")";
    match.message = msg.str();
  }
  return matches;
}

}  // namespace kecra::perception
