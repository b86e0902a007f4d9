// The two arms of the cell. Arm 0 is the right arm, arm 1 the left (as the paper's pose format
// numbers them), seen from behind the arms looking along world +x.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "kecra/core/enum_names.hpp"

namespace kecra::vocab {

enum class Arm { kRight = 0, kLeft = 1 };
inline constexpr std::array<Arm, 2> kArms = {Arm::kRight, Arm::kLeft};

inline constexpr EnumName<Arm> kArmNames[] = {{Arm::kRight, "right"}, {Arm::kLeft, "left"}};
static_assert(IsCompleteTable(kArmNames));

// "right" or "left".
constexpr const char* ArmName(Arm arm) { return NameOf(kArmNames, arm); }
// Parses "right" or "left"; nullopt otherwise.
constexpr std::optional<Arm> ParseArm(std::string_view name) { return ValueOf(kArmNames, name); }
// The other arm.
constexpr Arm OtherArm(Arm arm) { return arm == Arm::kLeft ? Arm::kRight : Arm::kLeft; }

}  // namespace kecra::vocab
