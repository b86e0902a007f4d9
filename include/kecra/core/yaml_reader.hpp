// The strict reader of one YAML file (a scenario, a suite): every failure is an InputError that
// names FILE:LINE:COLUMN, what was found there and what was expected.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace kecra {

// What a YAML node is, for messages: its text if scalar (quoted), else its kind.
std::string ShownYaml(const YAML::Node& node);

class YamlReader {
 public:
  // `document` names the kind of file in messages ("scenario", "suite"); `top_keys` is what the
  // top-level map is expected to hold, for the message when it is not a map.
  YamlReader(std::filesystem::path path, std::string document, std::string top_keys);

  const std::filesystem::path& path() const { return path_; }

  // Reads and parses the file: a missing file, YAML syntax errors, a top level that is not a map
  // and a second document in the file are InputErrors with their position.
  YAML::Node Parse() const;

  // Throws InputError "FILE:LINE:COL: what; expected expected" at `at`'s position.
  // Throws InputError at the first node with a YAML tag (`!!str`, `!custom`): tags are not read.
  void RefuseTags(const YAML::Node& node) const;
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& what, const std::string& expected) const;

  // Checks that `map` is a map whose keys are all in `allowed`, without duplicates.
  void CheckKeys(const YAML::Node& map, const std::string& context, const std::vector<std::string>& allowed) const;
  // The value under a required key.
  YAML::Node Required(const YAML::Node& map, const std::string& key, const std::string& context, const std::string& expected) const;

  std::string String(const YAML::Node& node, const std::string& context) const;
  // A finite number.
  double Number(const YAML::Node& node, const std::string& context) const;
  // A finite number >= 0.
  double NonNegative(const YAML::Node& node, const std::string& context) const;
  // An integer in [min, max].
  long Integer(const YAML::Node& node, const std::string& context, long min, long max) const;
  // true/false (also yes/no, on/off as YAML 1.1 spells them).
  bool Boolean(const YAML::Node& node, const std::string& context) const;
  // A list of strings (a single string is not a list).
  std::vector<std::string> StringList(const YAML::Node& node, const std::string& context) const;

 private:
  std::filesystem::path path_;
  std::string document_;
  std::string top_keys_;
};

}  // namespace kecra
