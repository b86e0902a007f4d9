// The perception pipeline: rendered RGB-D frame + object names -> objects with names, sizes and
// positions; and the oracle that builds the same result from the simulator's ground truth.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "kecra/perception/encoders.hpp"
#include "kecra/perception/localisation.hpp"
#include "kecra/perception/recognition.hpp"
#include "kecra/perception/segmentation.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::perception {

// Who produced a result: the camera pipeline or the simulator's ground truth (ablations only).
enum class PerceptionMode { kRenderedRgbd, kOracle };

// "perception: rendered RGB-D" or "oracle: ground truth".
const char* PerceptionModeLabel(PerceptionMode mode);

// One object found for a query.
struct PerceivedObject {
  std::string name;            // the query that found it, e.g. "red cube"
  Vec3 centre = Vec3::Zero();  // world frame, m
  Vec3 size = Vec3::Zero();    // length, width, height, m
  double yaw = 0.0;            // rad
  double score = 1.0;          // Score(i) of Eq. (1) (1 for the oracle)
  double similarity = 1.0;     // cosine similarity (1 for the oracle)
  int candidate = -1;          // candidate index (-1 for the oracle)
};

// Wall time of each stage, ms.
struct StageTimings {
  double segmentation_ms = 0.0;
  double localisation_ms = 0.0;
  double recognition_ms = 0.0;
};

struct PerceptionResult {
  PerceptionMode mode = PerceptionMode::kRenderedRgbd;
  std::vector<std::string> queries;      // normalised, in the order asked
  std::vector<PerceivedObject> objects;  // found objects, in query order
  std::vector<std::string> not_found;    // queries with no match, in query order
  std::vector<std::string> messages;     // what went wrong (bad query, no table, ...)
  SegmentationResult segmentation;       // empty for the oracle
  std::vector<CandidateMeasurement> measurements;  // one per candidate
  std::vector<QueryMatch> matches;       // one per query (empty for the oracle)
  StageTimings timings;
};

struct PerceptionOptions {
  SegmentationOptions segmentation;
  RecognitionOptions recognition;
};

// Segmentation -> localisation of every candidate -> recognition (the image encoder uses the
// measured size and shape) -> objects. Stateless between calls; one per thread.
class Perceiver {
 public:
  // The classical pipeline with the hand-built encoders over assets/perception/lexicon.json.
  static std::unique_ptr<Perceiver> CreateDefault(const PerceptionOptions& options = {});
  Perceiver(std::unique_ptr<TextEncoder> text_encoder, std::unique_ptr<ImageEncoder> image_encoder,
            const PerceptionOptions& options);

  // Finds the named objects in a frame (rgb + depth + camera; labels are not read). Bad input
  // (no queries, unknown words, no table) gives an empty result with messages, never a throw.
  PerceptionResult Perceive(const render::Frame& frame, const std::vector<std::string>& queries) const;
  const PerceptionOptions& options() const { return options_; }

 private:
  std::unique_ptr<TextEncoder> text_encoder_;
  std::unique_ptr<ImageEncoder> image_encoder_;
  PerceptionOptions options_;
};

// The oracle: the queried objects that rest on or above the table, from the state's poses
// (names matched to display names; unknown names are reported as not found). Ablations only.
PerceptionResult PerceiveOracle(const sim::SceneState& state, const std::vector<std::string>& queries);

// Ground-truth size of an object (length ≥ width, height; m) in its current pose.
Vec3 TrueObjectSize(const sim::SceneState& state, int object);

}  // namespace kecra::perception
