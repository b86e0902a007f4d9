// Localisation of segmented candidates: 3-D centre and dimensions from the depth over the whole
// mask with robust statistics, and the appearance cues (colour, shape) the image encoder uses.
#pragma once

#include <vector>

#include "kecra/perception/lexicon.hpp"
#include "kecra/perception/segmentation.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::perception {

// Measurements of one candidate in the world frame.
struct CandidateMeasurement {
  Vec3 centre = Vec3::Zero();  // centre of the object's bounding box, world frame, m
  Vec3 size = Vec3::Zero();    // length (≥ width), width (footprint on the table) and height, m
  double yaw = 0.0;            // direction of the length axis in the table plane, rad in [0, π)
  double bottom_m = 0.0;       // height of the object's bottom above the table, m
  double roundness = 1.0;      // footprint convex-hull area / footprint rectangle area
  Lab colour{};                // median CIELAB of the mask's brightest 30 %
  int pixels = 0;
};

// Measures every candidate: heights from the table plane (top face = 97th percentile, bottom =
// 1st percentile, snapped to the table when within 12 mm), footprint from the minimum-area
// rectangle of the mask's points projected onto the plane (widened by a quarter pixel's
// footprint), merged with the footprint of candidates stacked on it (its own top face is hidden);
// colour = median CIELAB of the brightest 30 % of the mask (the lit top face, least shaded).
// `segmentation` must come from `frame`.
std::vector<CandidateMeasurement> MeasureCandidates(const render::Frame& frame,
                                                    const SegmentationResult& segmentation);

// A world point (m) expressed in an arm's base frame (x forward, z up), m.
Vec3 PointInBase(const sim::SceneModel& scene, sim::ArmSide side, const Vec3& world_point);

}  // namespace kecra::perception
