// Numbers in JSON records read back (checkpoints, results rows): nlohmann converts a floating-point
// number to an integer field with a plain cast, which is undefined behaviour outside the integer's
// range (found by fuzz_stored_records). Records this program writes hold no such number.
#pragma once

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "kecra/core/error.hpp"

namespace kecra {

// The largest magnitude a floating-point number in a record may have: every integer field is an
// int or wider, and every measured quantity (seconds, metres, similarities) is far smaller.
inline constexpr double kMaxRecordFloat = 2147483647.0;

// Throws Error naming `what` and the place (a JSON pointer) of the first floating-point number in
// `json` beyond ±kMaxRecordFloat.
inline void RequireRecordNumbers(const nlohmann::json& json, const std::string& what, const std::string& at = "") {
  if (json.is_number_float()) {
    const double value = json.get<double>();
    if (!(std::abs(value) <= kMaxRecordFloat)) {
      throw Error(what + " cannot be read: the number at '" + (at.empty() ? "/" : at) + "' is out of range");
    }
  } else if (json.is_array()) {
    for (std::size_t i = 0; i < json.size(); ++i) RequireRecordNumbers(json[i], what, at + "/" + std::to_string(i));
  } else if (json.is_object()) {
    for (auto it = json.begin(); it != json.end(); ++it) RequireRecordNumbers(it.value(), what, at + "/" + it.key());
  }
}

}  // namespace kecra
