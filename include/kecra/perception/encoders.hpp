// The two encoders of the paper's Eq. (1): text -> feature vector and masked image crop -> feature
// vector of the same space. The defaults are hand-built from the lexicon (colour anchors in
// CIELAB, shape anchors from noun priors); a learned encoder (e.g. CLIP) can implement the same
// interfaces.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/perception/lexicon.hpp"
#include "kecra/perception/localisation.hpp"
#include "kecra/perception/segmentation.hpp"

namespace kecra::perception {

// A feature vector; encoders return it L2-normalised (or all zero when nothing is known).
using FeatureVector = std::vector<double>;

// Cosine similarity of two vectors of the same length (0 when either is zero). Throws
// InputError when the lengths differ.
double CosineSimilarity(const FeatureVector& a, const FeatureVector& b);

// Maps an object name ("red cube") to a unit feature vector.
class TextEncoder {
 public:
  virtual ~TextEncoder() = default;
  // The feature vector of a name, or nullopt when the encoder knows none of its words
  // (`why` then says which words were unknown).
  virtual std::optional<FeatureVector> Encode(std::string_view name, std::string* why) const = 0;
  // Length of the vectors.
  virtual int dimension() const = 0;
};

// Maps one masked candidate of a frame to a unit feature vector of the text encoder's space.
class ImageEncoder {
 public:
  virtual ~ImageEncoder() = default;
  // The feature vector of the candidate; `measurement` holds the geometric cues already computed.
  virtual FeatureVector Encode(const render::Frame& frame, const Candidate& candidate,
                               const CandidateMeasurement& measurement) const = 0;
  virtual int dimension() const = 0;
};

// Layout of the hand-built space: [colour anchors..., other colour, noun anchors..., other shape],
// each block centred (its mean removed) and scaled so that the two blocks weigh as the tuning says.
class HandBuiltTextEncoder final : public TextEncoder {
 public:
  explicit HandBuiltTextEncoder(Lexicon lexicon);
  std::optional<FeatureVector> Encode(std::string_view name, std::string* why) const override;
  int dimension() const override;

 private:
  Lexicon lexicon_;
};

class HandBuiltImageEncoder final : public ImageEncoder {
 public:
  explicit HandBuiltImageEncoder(Lexicon lexicon);
  FeatureVector Encode(const render::Frame& frame, const Candidate& candidate,
                       const CandidateMeasurement& measurement) const override;
  int dimension() const override;
  // Activations of the colour anchors (then "other") for a CIELAB colour, summing to 1.
  std::vector<double> ColourActivations(const Lab& colour) const;
  // Activations of the noun anchors (then "other") for measured size (m) and roundness, sum 1.
  std::vector<double> ShapeActivations(const Vec3& size, double roundness) const;

 private:
  Lexicon lexicon_;
};

}  // namespace kecra::perception
