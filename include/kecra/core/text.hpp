// Small text helpers shared by the parsers of people's and models' words. ASCII only: bytes
// outside ASCII are kept as they are (lower-casing) or treated as separators (words).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kecra {

// `text` with ASCII letters lower-cased.
std::string Lower(std::string text);
// `text` without leading and trailing white space (space, tab, line breaks, vertical tab, form feed).
std::string Trim(std::string_view text);
// The lower-cased words of `text`: runs of ASCII letters and digits; everything else separates.
std::vector<std::string> Words(std::string_view text);
// `items` joined with `separator`.
std::string Join(const std::vector<std::string>& items, std::string_view separator = ", ");

}  // namespace kecra
