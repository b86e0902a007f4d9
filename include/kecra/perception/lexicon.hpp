// The perception lexicon: colour words with their CIELAB prototypes and object nouns with shape
// priors, loaded from a data file (assets/perception/lexicon.json), and colour conversions.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/core/geometry.hpp"

namespace kecra::perception {

// CIE L*a*b* colour (D65 white): L in [0, 100], a and b roughly in [-128, 128].
using Lab = std::array<double, 3>;

// CIELAB of an 8-bit sRGB colour (D65).
Lab SrgbToLab(unsigned char r, unsigned char g, unsigned char b);
// CIELAB of an sRGB colour given as floats in [0, 1] (e.g. an MJCF rgba).
Lab SrgbToLab(double r, double g, double b);

// A colour word and its prototype.
struct ColourEntry {
  std::string name;                  // canonical, e.g. "purple"
  std::vector<std::string> aliases;  // other spellings, e.g. "violet"
  Lab lab{};
};

// An object noun and the shape prior of what it names.
struct NounEntry {
  std::string name;                  // canonical, e.g. "beer can"
  std::vector<std::string> aliases;  // e.g. "can", "beer"
  Vec3 size = Vec3::Zero();          // typical length (≥ width), width, height, m
  double roundness = 1.0;            // footprint area / bounding-rectangle area: 1 box, π/4 cylinder
};

// Tuning of the hand-built encoders, stored with the words they apply to.
struct EncoderTuning {
  double colour_sigma = 25.0;          // ΔE (lightness-weighted CIELAB distance) of one sigma
  double lightness_weight = 0.3;       // weight of ΔL in ΔE; shading changes lightness most
  double other_colour_sigmas = 2.0;    // distance, in sigmas, of the constant "other colour" anchor
  double size_log_sigma = 0.25;        // one sigma of |log(measured / prior)| per dimension
  double roundness_sigma = 0.08;       // one sigma of roundness
  double other_shape_sigmas = 2.5;     // distance, in sigmas, of the constant "other shape" anchor
  double colour_weight = 0.7071067811865476;  // weight of the colour block (blocks' squares sum to 1)
};

// The words a query may use. Immutable once loaded.
class Lexicon {
 public:
  // Loads a lexicon JSON file. Throws InputError naming the file and the bad field.
  static Lexicon Load(const std::filesystem::path& path);
  // Loads assets/perception/lexicon.json.
  static Lexicon LoadDefault();

  const std::vector<ColourEntry>& colours() const { return colours_; }
  const std::vector<NounEntry>& nouns() const { return nouns_; }
  const EncoderTuning& tuning() const { return tuning_; }
  // Index of the colour with this name or alias (lower case), or nullopt.
  std::optional<int> FindColour(std::string_view word) const;
  // Index of the noun with this name or alias (lower case, may be several words), or nullopt.
  std::optional<int> FindNoun(std::string_view words) const;
  // The longest number of words of any noun or alias (for greedy phrase matching).
  int max_noun_words() const { return max_noun_words_; }

 private:
  std::vector<ColourEntry> colours_;
  std::vector<NounEntry> nouns_;
  EncoderTuning tuning_;
  int max_noun_words_ = 1;
};

// Lower-cases and trims a name and collapses inner whitespace to single spaces.
std::string NormaliseName(std::string_view text);

}  // namespace kecra::perception
