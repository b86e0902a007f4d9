// Segmentation of a rendered RGB-D frame into tabletop object candidates: a robust (RANSAC) fit
// of the table plane from depth, removal of the table, and connected regions of what stands on it,
// split by 3-D discontinuities and by chromaticity so that stacked cubes get one mask each.
// Uses only RGB, depth and the camera model: never the renderer's ground-truth labels.
#pragma once

#include <cstdint>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "kecra/core/geometry.hpp"
#include "kecra/render/renderer.hpp"

namespace kecra::perception {

// The table's top plane in the world frame: height(p) = normal·p + offset.
struct TablePlane {
  Vec3 normal = Vec3::UnitZ();  // unit, pointing up (away from the table), world frame
  double offset = 0.0;          // m
  int inlier_pixels = 0;        // pixels within the inlier tolerance of the plane
  double rms_m = 0.0;           // RMS distance of the inliers to the plane, m

  // Signed height of a world point (m) above the plane, m.
  double Height(const Vec3& world_point) const { return normal.dot(world_point) + offset; }
};

struct SegmentationOptions {
  std::uint64_t seed = 0x6b65637261ULL;  // RANSAC's local RNG seed (fixed: the result is repeatable)
  int ransac_iterations = 200;
  double plane_tolerance_m = 0.004;    // inlier distance to the plane
  double max_table_tilt_deg = 25.0;    // the table's normal must be this close to world up
  double min_table_fraction = 0.05;    // of the valid depth pixels, else "no table in view"
  double min_object_height_m = 0.004;  // a pixel this far above the plane belongs to an object
  double neighbour_gap_m = 0.01;       // 3-D gap that separates neighbouring pixels (plus 3 px)
  double chroma_step = 0.07;           // rgb-chromaticity step between neighbours that splits regions
  double max_object_height_m = 0.35;   // taller clusters (arms) are not tabletop objects
  double max_object_footprint_m = 0.35;  // wider clusters are not tabletop objects
  double max_bottom_height_m = 0.02;   // a cluster must reach down to the table (or be occluded)
  int min_region_pixels_640 = 20;      // smallest mask at 640 px width (scales with image area)
};

// One object candidate: a mask of pixels in the frame.
struct Candidate {
  std::vector<int> pixels;  // indices v·width + u of the mask's pixels, row-major
  cv::Rect box;             // bounding box, px
  int cluster = -1;         // index of the 3-D connected cluster it came from (stacks share one)
  bool bottom_occluded = false;  // the cluster's foot is hidden behind a nearer object
};

// What segmentation found, plus the per-pixel data the later stages reuse.
struct SegmentationResult {
  std::optional<TablePlane> table;  // nullopt when no table is in view
  std::vector<Candidate> candidates;
  std::string message;              // why the result is empty, or "" when it is not
  int rejected_clusters = 0;        // clusters dropped as implausible (arms, border, floating)
  cv::Mat heights;                  // CV_32FC1 height above the table, m (NaN where invalid)
};

// Segments a frame (rgb and depth required; labels ignored). Never throws on bad frames: an
// empty result with a message instead.
SegmentationResult SegmentFrame(const render::Frame& frame, const SegmentationOptions& options = {});

}  // namespace kecra::perception
