#include "kecra/perception/encoders.hpp"

#include <cmath>
#include <sstream>

#include "kecra/core/error.hpp"

namespace kecra::perception {
namespace {

// Centres a block (removes its mean), L2-normalises it and scales it by `weight`; all zero stays zero.
void AppendBlock(const std::vector<double>& block, double weight, FeatureVector* out) {
  double mean = 0.0;
  for (double x : block) mean += x;
  mean /= static_cast<double>(block.size());
  double norm = 0.0;
  for (double x : block) norm += (x - mean) * (x - mean);
  norm = std::sqrt(norm);
  for (double x : block) out->push_back(norm > 1e-12 ? weight * (x - mean) / norm : 0.0);
}

void Normalise(FeatureVector* v) {
  double norm = 0.0;
  for (double x : *v) norm += x * x;
  norm = std::sqrt(norm);
  if (norm > 1e-12) {
    for (double& x : *v) x /= norm;
  }
}

std::vector<std::string> Words(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::vector<std::string> words;
  std::string word;
  while (in >> word) words.push_back(word);
  return words;
}

}  // namespace

double CosineSimilarity(const FeatureVector& a, const FeatureVector& b) {
  if (a.size() != b.size()) {
    throw InputError("cosine similarity of vectors of different lengths " + std::to_string(a.size()) + " and " +
                     std::to_string(b.size()));
  }
  double dot = 0.0, na = 0.0, nb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    dot += a[i] * b[i];
    na += a[i] * a[i];
    nb += b[i] * b[i];
  }
  if (na < 1e-24 || nb < 1e-24) return 0.0;
  return dot / std::sqrt(na * nb);
}

HandBuiltTextEncoder::HandBuiltTextEncoder(Lexicon lexicon) : lexicon_(std::move(lexicon)) {}

int HandBuiltTextEncoder::dimension() const {
  return static_cast<int>(lexicon_.colours().size() + lexicon_.nouns().size()) + 2;
}

std::optional<FeatureVector> HandBuiltTextEncoder::Encode(std::string_view name, std::string* why) const {
  const std::vector<std::string> words = Words(NormaliseName(name));
  std::vector<double> colour(lexicon_.colours().size() + 1, 0.0);
  std::vector<double> shape(lexicon_.nouns().size() + 1, 0.0);
  bool any_colour = false, any_noun = false;
  std::vector<std::string> unknown;
  for (size_t i = 0; i < words.size();) {
    // Longest noun phrase first ("beer can" before "beer"), then a colour word.
    bool matched = false;
    for (int len = std::min<int>(lexicon_.max_noun_words(), static_cast<int>(words.size() - i)); len >= 1; --len) {
      std::string phrase = words[i];
      for (int k = 1; k < len; ++k) phrase += " " + words[i + k];
      if (auto noun = lexicon_.FindNoun(phrase)) {
        shape[*noun] = 1.0;
        any_noun = matched = true;
        i += len;
        break;
      }
    }
    if (matched) continue;
    if (auto c = lexicon_.FindColour(words[i])) {
      colour[*c] = 1.0;
      any_colour = true;
    } else {
      unknown.push_back(words[i]);
    }
    ++i;
  }
  if (!any_colour && !any_noun) {
    if (why) {
      *why = words.empty() ? "the query is empty" : "no known colour or object word in '" + NormaliseName(name) + "'";
    }
    return std::nullopt;
  }
  if (why) {
    *why = "";
    for (const auto& word : unknown) *why += (why->empty() ? "ignored unknown words: " : ", ") + word;
  }
  const double wc = lexicon_.tuning().colour_weight;
  const double ws = std::sqrt(1.0 - wc * wc);
  FeatureVector v;
  v.reserve(colour.size() + shape.size());
  AppendBlock(colour, any_colour ? wc : 0.0, &v);  // an unstated colour says nothing about colour
  AppendBlock(shape, any_noun ? ws : 0.0, &v);
  Normalise(&v);
  return v;
}

HandBuiltImageEncoder::HandBuiltImageEncoder(Lexicon lexicon) : lexicon_(std::move(lexicon)) {}

int HandBuiltImageEncoder::dimension() const {
  return static_cast<int>(lexicon_.colours().size() + lexicon_.nouns().size()) + 2;
}

std::vector<double> HandBuiltImageEncoder::ColourActivations(const Lab& colour) const {
  const EncoderTuning& t = lexicon_.tuning();
  std::vector<double> act;
  double sum = 0.0;
  for (const ColourEntry& entry : lexicon_.colours()) {
    const double dl = t.lightness_weight * (colour[0] - entry.lab[0]);
    const double da = colour[1] - entry.lab[1], db = colour[2] - entry.lab[2];
    const double d2 = (dl * dl + da * da + db * db) / (t.colour_sigma * t.colour_sigma);
    act.push_back(std::exp(-0.5 * d2));
    sum += act.back();
  }
  act.push_back(std::exp(-0.5 * t.other_colour_sigmas * t.other_colour_sigmas));
  sum += act.back();
  for (double& a : act) a /= sum;
  return act;
}

std::vector<double> HandBuiltImageEncoder::ShapeActivations(const Vec3& size, double roundness) const {
  const EncoderTuning& t = lexicon_.tuning();
  std::vector<double> act;
  double sum = 0.0;
  for (const NounEntry& noun : lexicon_.nouns()) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double r = std::log(std::max(size[k], 1e-4) / noun.size[k]) / t.size_log_sigma;
      d2 += r * r;
    }
    const double dr = (roundness - noun.roundness) / t.roundness_sigma;
    d2 += dr * dr;
    act.push_back(std::exp(-0.5 * d2));
    sum += act.back();
  }
  act.push_back(std::exp(-0.5 * t.other_shape_sigmas * t.other_shape_sigmas));
  sum += act.back();
  for (double& a : act) a /= sum;
  return act;
}

FeatureVector HandBuiltImageEncoder::Encode(const render::Frame& /*frame*/, const Candidate& /*candidate*/,
                                            const CandidateMeasurement& m) const {
  const double wc = lexicon_.tuning().colour_weight;
  const double ws = std::sqrt(1.0 - wc * wc);
  FeatureVector v;
  AppendBlock(ColourActivations(m.colour), wc, &v);
  AppendBlock(ShapeActivations(m.size, m.roundness), ws, &v);
  Normalise(&v);
  return v;
}

}  // namespace kecra::perception
