#include "kecra/core/yaml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/text.hpp"

namespace kecra {

std::string ShownYaml(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + Abbreviated(node.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
      return "nothing (null)";
    default:
      return "an undefined value";
  }
}

YamlReader::YamlReader(std::filesystem::path path, std::string document, std::string top_keys)
    : path_(std::move(path)), document_(std::move(document)), top_keys_(std::move(top_keys)) {}

YAML::Node YamlReader::Parse() const {
  const std::string text = ReadInputFile(path_, document_ + " file");
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path_.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg + "; expected well-formed YAML");
  }
  if (documents.size() > 1) {
    Fail(documents[1], "a second YAML document in the " + document_ + " file", "one document per file");
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents[0];
  RefuseTags(root);
  if (!root.IsMap()) {
    throw InputError(path_.string() + ":1:1: the " + document_ + " is " + ShownYaml(root) + "; expected a map with keys " + top_keys_);
  }
  return root;
}

void YamlReader::RefuseTags(const YAML::Node& node) const {
  // Untagged nodes read "?" (plain) or "!" (quoted); anything else was written by hand.
  const std::string& tag = node.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") {
    Fail(node, "a YAML tag (" + Abbreviated(tag) + ")", "plain values: tags are not read, so remove it");
  }
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) RefuseTags(item);
  } else if (node.IsMap()) {
    for (const auto& kv : node) {
      RefuseTags(kv.first);
      RefuseTags(kv.second);
    }
  }
}

void YamlReader::Fail(const YAML::Node& at, const std::string& what, const std::string& expected) const {
  const YAML::Mark mark = at.Mark();
  std::ostringstream out;
  out << path_.string() << ':' << std::max(mark.line, 0) + 1 << ':' << std::max(mark.column, 0) + 1 << ": " << what << "; expected "
      << expected;
  throw InputError(out.str());
}

void YamlReader::CheckKeys(const YAML::Node& map, const std::string& context, const std::vector<std::string>& allowed) const {
  if (!map.IsMap()) Fail(map, context + " is " + ShownYaml(map), "a map with keys " + Join(allowed));
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) Fail(kv.first, "a key of " + context + " is " + ShownYaml(kv.first), "a plain key");
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      Fail(kv.first, "unknown key '" + key + "' in " + context, "one of " + Join(allowed));
    }
    if (!seen.insert(key).second) Fail(kv.first, "duplicate key '" + key + "' in " + context, "each key once");
  }
}

YAML::Node YamlReader::Required(const YAML::Node& map, const std::string& key, const std::string& context,
                                const std::string& expected) const {
  YAML::Node value = map[key];
  if (!value.IsDefined()) Fail(map, "missing required key '" + key + "' in " + context, expected);
  return value;
}

std::string YamlReader::String(const YAML::Node& node, const std::string& context) const {
  if (!node.IsScalar()) Fail(node, context + " is " + ShownYaml(node), "a string");
  return node.Scalar();
}

double YamlReader::Number(const YAML::Node& node, const std::string& context) const {
  if (!node.IsScalar()) Fail(node, context + " is " + ShownYaml(node), "a number");
  const std::string& text = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    Fail(node, context + " is '" + text + "', not a number", "a finite number");
  }
  return value;
}

double YamlReader::NonNegative(const YAML::Node& node, const std::string& context) const {
  const double value = Number(node, context);
  if (value < 0) Fail(node, context + " is negative (" + node.Scalar() + ")", "a number >= 0");
  return value;
}

long YamlReader::Integer(const YAML::Node& node, const std::string& context, long min, long max) const {
  if (!node.IsScalar()) Fail(node, context + " is " + ShownYaml(node), "an integer");
  const std::string& text = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    Fail(node, context + " is '" + text + "', not an integer", "an integer");
  }
  if (value < min || value > max) {
    Fail(node, context + " is " + text + ", out of range", "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

bool YamlReader::Boolean(const YAML::Node& node, const std::string& context) const {
  const std::string text = Lower(String(node, context));
  if (text == "true" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "no" || text == "off") return false;
  Fail(node, context + " is '" + node.Scalar() + "'", "true or false");
}

std::vector<std::string> YamlReader::StringList(const YAML::Node& node, const std::string& context) const {
  if (!node.IsSequence()) Fail(node, context + " is " + ShownYaml(node), "a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(String(node[i], context + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace kecra
