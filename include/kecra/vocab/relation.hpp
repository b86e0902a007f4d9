// The spatial relations a plan can name between an object and a reference object. The words of
// an instruction ("beside", "next to") are resolved into one of these by the planner; the goal
// predicates of a scenario use the same relations (scenario::PredicateKind adds stacked, upright
// and on_table). Directions are as the operator sees the table from behind the arms: left +y,
// right -y, in front +x (away from the arms), behind -x, in the world frame.
#pragma once

#include <optional>
#include <string_view>

#include "kecra/core/enum_names.hpp"

namespace kecra::vocab {

enum class Relation { kOnTop, kLeftOf, kRightOf, kInFrontOf, kBehind, kAt };

inline constexpr EnumName<Relation> kRelationNames[] = {
    {Relation::kOnTop, "on_top"},         {Relation::kLeftOf, "left_of"}, {Relation::kRightOf, "right_of"},
    {Relation::kInFrontOf, "in_front_of"}, {Relation::kBehind, "behind"}, {Relation::kAt, "at"}};
static_assert(IsCompleteTable(kRelationNames));

// "on_top", "left_of", "right_of", "in_front_of", "behind" or "at".
constexpr const char* RelationName(Relation relation) { return NameOf(kRelationNames, relation); }
// Parses the names above; nullopt otherwise.
constexpr std::optional<Relation> ParseRelation(std::string_view name) { return ValueOf(kRelationNames, name); }

}  // namespace kecra::vocab
