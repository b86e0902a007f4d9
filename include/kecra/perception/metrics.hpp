// Perception metrics against ground truth for one frame: detection precision/recall, position and
// size error per object. The benchmark runner stores PerceptionMetrics per trial.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "kecra/perception/pipeline.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::perception {

// Outcome for one query.
struct ObjectMetrics {
  std::string query;
  int truth_object = -1;      // index into SceneModel::objects() of the named object, or -1
  bool truth_present = false; // the named object is on the table and visible in the frame
  bool detected = false;      // the pipeline reported an object for the query
  bool correct = false;       // detected within the match radius of the named object
  double position_error_m = 0.0;  // |estimated centre − true centre| (when detected and present)
  double size_error_m = 0.0;      // max over length, width, height of |estimated − true|
};

struct PerceptionMetrics {
  int true_positives = 0;   // detections of present objects within the match radius
  int false_positives = 0;  // detections of absent objects or at a wrong place
  int false_negatives = 0;  // present, visible objects that were asked for and not detected
  double precision = 1.0;   // TP / (TP + FP); 1 with no detections
  double recall = 1.0;      // TP / (TP + FN); 1 with nothing to find
  double mean_position_error_m = 0.0;  // over true positives
  double max_position_error_m = 0.0;
  double mean_size_error_m = 0.0;
  double max_size_error_m = 0.0;
  std::vector<ObjectMetrics> objects;  // in query order
};

// Scores a result against the state it was rendered from. `labels` (the frame's ground-truth
// label image, may be empty) decides visibility: an object with no visible pixel is not counted
// as missed. A detection counts as correct within `match_radius_m` of the true centre.
PerceptionMetrics EvaluatePerception(const sim::SceneState& state, const PerceptionResult& result,
                                     const cv::Mat& labels, double match_radius_m = 0.03);

// Multi-line human-readable summary of the metrics, fixed decimals.
std::string FormatMetrics(const PerceptionMetrics& metrics);

}  // namespace kecra::perception
