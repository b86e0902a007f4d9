#include "kecra/perception/lexicon.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"

namespace kecra::perception {
namespace {

double SrgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double LabF(double t) {
  constexpr double kEpsilon = 216.0 / 24389.0;
  constexpr double kKappa = 24389.0 / 27.0;
  return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0) / 116.0;
}

int WordCount(const std::string& text) {
  std::istringstream in(text);
  std::string word;
  int n = 0;
  while (in >> word) ++n;
  return n;
}

std::vector<std::string> ReadAliases(const nlohmann::json& entry) {
  std::vector<std::string> aliases;
  if (entry.contains("aliases")) {
    for (const auto& a : entry.at("aliases")) aliases.push_back(NormaliseName(a.get<std::string>()));
  }
  return aliases;
}

}  // namespace

Lab SrgbToLab(double r, double g, double b) {
  const double lr = SrgbToLinear(r), lg = SrgbToLinear(g), lb = SrgbToLinear(b);
  const double x = (0.4124564 * lr + 0.3575761 * lg + 0.1804375 * lb) / 0.95047;
  const double y = 0.2126729 * lr + 0.7151522 * lg + 0.0721750 * lb;
  const double z = (0.0193339 * lr + 0.1191920 * lg + 0.9503041 * lb) / 1.08883;
  const double fx = LabF(x), fy = LabF(y), fz = LabF(z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Lab SrgbToLab(unsigned char r, unsigned char g, unsigned char b) {
  return SrgbToLab(r / 255.0, g / 255.0, b / 255.0);
}

std::string NormaliseName(std::string_view text) {
  std::string out;
  bool pending_space = false;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out.push_back(' ');
    pending_space = false;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

Lexicon Lexicon::Load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open perception lexicon " + path.string());
  Lexicon lexicon;
  std::string field = "(file)";
  try {
    const nlohmann::json doc = nlohmann::json::parse(in);
    if (doc.contains("tuning")) {
      const auto& t = doc.at("tuning");
      EncoderTuning& k = lexicon.tuning_;
      auto read = [&](const char* name, double& value) {
        field = std::string("tuning.") + name;
        if (t.contains(name)) value = t.at(name).get<double>();
        if (!std::isfinite(value) || value <= 0) {
          throw InputError("perception lexicon " + path.string() + ": " + field + " = " +
                           std::to_string(value) + " must be a positive number");
        }
      };
      read("colour_sigma", k.colour_sigma);
      read("lightness_weight", k.lightness_weight);
      read("other_colour_sigmas", k.other_colour_sigmas);
      read("size_log_sigma", k.size_log_sigma);
      read("roundness_sigma", k.roundness_sigma);
      read("other_shape_sigmas", k.other_shape_sigmas);
      read("colour_weight", k.colour_weight);
      if (k.colour_weight >= 1.0) {
        throw InputError("perception lexicon " + path.string() + ": tuning.colour_weight = " +
                         std::to_string(k.colour_weight) + " must be below 1");
      }
    }
    field = "colours";
    for (const auto& entry : doc.at("colours")) {
      ColourEntry colour;
      colour.name = NormaliseName(entry.at("name").get<std::string>());
      field = "colours." + colour.name;
      const auto lab = entry.at("lab").get<std::vector<double>>();
      if (lab.size() != 3) throw InputError("perception lexicon " + path.string() + ": " + field + ".lab needs 3 values");
      colour.lab = {lab[0], lab[1], lab[2]};
      colour.aliases = ReadAliases(entry);
      lexicon.colours_.push_back(std::move(colour));
    }
    field = "nouns";
    for (const auto& entry : doc.at("nouns")) {
      NounEntry noun;
      noun.name = NormaliseName(entry.at("name").get<std::string>());
      field = "nouns." + noun.name;
      const auto size = entry.at("size").get<std::vector<double>>();
      if (size.size() != 3 || *std::min_element(size.begin(), size.end()) <= 0) {
        throw InputError("perception lexicon " + path.string() + ": " + field +
                         ".size needs 3 positive values [length, width, height] in m");
      }
      noun.size = Vec3(std::max(size[0], size[1]), std::min(size[0], size[1]), size[2]);
      noun.roundness = entry.value("roundness", 1.0);
      noun.aliases = ReadAliases(entry);
      lexicon.max_noun_words_ = std::max(lexicon.max_noun_words_, WordCount(noun.name));
      for (const auto& a : noun.aliases) lexicon.max_noun_words_ = std::max(lexicon.max_noun_words_, WordCount(a));
      lexicon.nouns_.push_back(std::move(noun));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError("perception lexicon " + path.string() + ": bad field " + field + ": " + e.what());
  }
  if (lexicon.colours_.empty() || lexicon.nouns_.empty()) {
    throw InputError("perception lexicon " + path.string() + " needs at least one colour and one noun");
  }
  return lexicon;
}

Lexicon Lexicon::LoadDefault() { return Load(AssetPath("perception/lexicon.json")); }

std::optional<int> Lexicon::FindColour(std::string_view word) const {
  for (size_t i = 0; i < colours_.size(); ++i) {
    const auto& c = colours_[i];
    if (c.name == word || std::find(c.aliases.begin(), c.aliases.end(), word) != c.aliases.end()) {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

std::optional<int> Lexicon::FindNoun(std::string_view words) const {
  for (size_t i = 0; i < nouns_.size(); ++i) {
    const auto& n = nouns_[i];
    if (n.name == words || std::find(n.aliases.begin(), n.aliases.end(), words) != n.aliases.end()) {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

}  // namespace kecra::perception
