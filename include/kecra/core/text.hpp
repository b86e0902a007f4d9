// Small text helpers shared by the parsers of people's and models' words. ASCII only: bytes
// outside ASCII are kept as they are (lower-casing) or treated as separators (words).
#pragma once

#include <cstddef>
#include <optional>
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
// The offset of the first byte of `text` that is not part of well-formed UTF-8 (an overlong form,
// a surrogate, a stray continuation byte, a truncated sequence); nullopt when all of it is.
std::optional<std::size_t> FirstInvalidUtf8(std::string_view text);
// `text` with each byte that is not part of well-formed UTF-8 replaced by U+FFFD, so that text
// from outside (a server's error body) can go into JSON records.
std::string ValidUtf8(std::string_view text);
// The most characters of an input value a message quotes (docs/limits.md).
inline constexpr std::size_t kMaxQuoted = 120;
// `text` for a message: as it is when at most `max` bytes, else its first `max` bytes (fewer, so
// as not to split a UTF-8 character) and "... (N characters)", so that a huge value never
// becomes a huge message.
std::string Abbreviated(std::string_view text, std::size_t max = kMaxQuoted);

}  // namespace kecra
