// One table per enum gives both directions, value → name and name → value, so that a name and
// its parser can never drift apart. Usage:
//   inline constexpr EnumName<Colour> kColourNames[] = {{Colour::kRed, "red"}, {Colour::kBlue, "blue"}};
//   NameOf(kColourNames, Colour::kRed) == "red"; ValueOf(kColourNames, "blue") == Colour::kBlue.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace kecra {

// One row of an enum's name table.
template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

// The name of `value` in `table`; "?" for a value the table lacks (a table that is not complete).
template <typename Enum, std::size_t N>
constexpr const char* NameOf(const EnumName<Enum> (&table)[N], Enum value) {
  for (const EnumName<Enum>& row : table) {
    if (row.value == value) return row.name;
  }
  return "?";
}

// The value named `name` in `table` (exact spelling), or nullopt.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> ValueOf(const EnumName<Enum> (&table)[N], std::string_view name) {
  for (const EnumName<Enum>& row : table) {
    if (name == row.name) return row.value;
  }
  return std::nullopt;
}

// The table's names for messages: "a, b or c".
template <typename Enum, std::size_t N>
std::string NameList(const EnumName<Enum> (&table)[N], const char* last_separator = " or ") {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    out += i == 0 ? "" : (i + 1 == N ? last_separator : ", ");
    out += table[i].name;
  }
  return out;
}

// True when no two rows share a value or a name and row i holds the enum's value i (so that a
// table lists a 0-based enum completely and in order); for static_assert next to each table.
template <typename Enum, std::size_t N>
constexpr bool IsCompleteTable(const EnumName<Enum> (&table)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(table[i].value) != i) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (std::string_view(table[i].name) == table[j].name) return false;
    }
  }
  return true;
}

}  // namespace kecra
