// Tabletop layouts for perception runs until scenario files exist: a seeded random layout of the
// four cubes (each in its arm's reachable zone) and placing named objects on the table.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/sim/scene.hpp"

namespace kecra::perception {

// One object placed upright on the table.
struct Placement {
  int object = -1;             // index into SceneModel::objects()
  Vec3 position = Vec3::Zero();  // centre, world frame, m
};

// Four cubes at random: red and blue (right arm) at y in [-0.55, -0.25], green and purple (left
// arm) at y in [0.25, 0.55], x in [0.4, 0.75], centres at least 8 cm apart, resting on the table.
// The same seed gives the same layout on every machine (own uniform draws from mt19937_64).
std::vector<Placement> RandomCubeLayout(const sim::SceneModel& scene, std::uint64_t seed);

// Placement of an object resting upright on the table top at (x, y) in the world frame, m.
Placement OnTable(const sim::SceneModel& scene, int object, double x, double y);

// Parses "NAME=x,y" (body or display name, world metres) into a table placement. Throws
// InputError naming the text for a bad form, an unknown object or a point off the table.
Placement ParsePlacement(const sim::SceneModel& scene, std::string_view text);

// Applies placements to a state (upright, at rest).
void ApplyPlacements(sim::SceneState& state, const std::vector<Placement>& placements);

}  // namespace kecra::perception
