#include "kecra/core/yaml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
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

namespace {

// The 1-based line where a second YAML document starts in `text`, if one does: a "---" line after
// content, or content (or "---") after a "..." line. Blank lines, comments and directives are not content.
std::optional<int> SecondDocumentLine(const std::string& text) {
  const auto marker = [](const std::string& line, const char* three) {
    return line.compare(0, 3, three) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
  };
  bool content = false, ended = false;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    if (marker(line, "---")) {
      if (content || ended) return number;
      content = true;  // the first document's explicit start; what follows on the line is its content
      continue;
    }
    if (marker(line, "...")) {
      ended = true;
      continue;
    }
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || (first == 0 && line[0] == '%')) continue;
    if (ended) return number;
    content = true;
  }
  return std::nullopt;
}

}  // namespace

YAML::Node YamlReader::Parse() const {
  const std::string text = ReadInputFile(path_, document_ + " file");
  // yaml-cpp 0.7 can loop for minutes on malformed UTF-8 and on control characters (both found by
  // fuzz_yaml_files), which YAML does not allow either: refuse them first.
  std::optional<std::size_t> bad = FirstInvalidUtf8(text);
  const auto control = std::find_if(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7F;
  });
  if (control != text.end() && (!bad || static_cast<std::size_t>(control - text.begin()) < *bad)) {
    bad = static_cast<std::size_t>(control - text.begin());
  }
  if (bad) {
    const std::size_t line_start = text.rfind('\n', *bad == 0 ? 0 : *bad - 1);
    const std::size_t line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(*bad), '\n')) + 1;
    const std::size_t column = line_start == std::string::npos || *bad == 0 ? *bad + 1 : *bad - line_start;
    char hex[8];
    std::snprintf(hex, sizeof(hex), "0x%02X", static_cast<unsigned char>(text[*bad]));
    throw InputError(path_.string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": byte " + hex +
                     (control != text.end() && static_cast<std::size_t>(control - text.begin()) == *bad ? " is a control character"
                                                                                                          : " is not UTF-8") +
                     "; expected a UTF-8 text file");
  }
  // One document per file. YAML::LoadAll can loop forever on malformed input (yaml-cpp 0.7, found
  // by fuzz_yaml_files), so the first document is read by YAML::Load and the markers of another
  // one are found in the text: "---" or "..." at the start of a line end a document wherever they
  // stand.
  if (const std::optional<int> second = SecondDocumentLine(text)) {
    throw InputError(path_.string() + ":" + std::to_string(*second) + ":1: a second YAML document in the " + document_ +
                     " file; expected one document per file");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path_.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg + "; expected well-formed YAML");
  }
  RefuseTags(root);
  if (!root.IsMap()) {
    // A whole file that is one scalar is most likely some other file: it is not quoted.
    const std::string what = root.IsScalar() ? "plain text of " + std::to_string(root.Scalar().size()) + " characters" : ShownYaml(root);
    throw InputError(path_.string() + ":1:1: the " + document_ + " file is " + what + ", not YAML keys; expected a map with keys " + top_keys_);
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
