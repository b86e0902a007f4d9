#include "kecra/perception/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"
#include "kecra/core/stage_clock.hpp"
#include "kecra/core/units.hpp"

namespace kecra::perception {
namespace {

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<std::string> NormaliseQueries(const std::vector<std::string>& queries) {
  std::vector<std::string> out;
  for (const auto& q : queries) {
    std::string name = NormaliseName(q);
    if (!name.empty() && std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

}  // namespace

const char* PerceptionModeLabel(PerceptionMode mode) {
  return mode == PerceptionMode::kOracle ? "oracle: ground truth" : "perception: rendered RGB-D";
}

std::unique_ptr<Perceiver> Perceiver::CreateDefault(const PerceptionOptions& options) {
  const Lexicon lexicon = Lexicon::LoadDefault();
  return std::make_unique<Perceiver>(std::make_unique<HandBuiltTextEncoder>(lexicon),
                                     std::make_unique<HandBuiltImageEncoder>(lexicon), options);
}

Perceiver::Perceiver(std::unique_ptr<TextEncoder> text_encoder, std::unique_ptr<ImageEncoder> image_encoder,
                     const PerceptionOptions& options)
    : text_encoder_(std::move(text_encoder)), image_encoder_(std::move(image_encoder)), options_(options) {
  if (!text_encoder_ || !image_encoder_) throw Error("Perceiver needs a text encoder and an image encoder");
  if (text_encoder_->dimension() != image_encoder_->dimension()) {
    throw Error("Perceiver: text encoder dimension " + std::to_string(text_encoder_->dimension()) +
                " differs from image encoder dimension " + std::to_string(image_encoder_->dimension()));
  }
}

PerceptionResult Perceiver::Perceive(const render::Frame& frame, const std::vector<std::string>& queries) const {
  const StageTimer timer(Stage::kPerception);
  PerceptionResult result;
  result.mode = PerceptionMode::kRenderedRgbd;
  result.queries = NormaliseQueries(queries);
  if (result.queries.empty()) {
    result.messages.push_back("empty query list: name at least one object, e.g. \"red cube, beer can\"");
    Log().warn("perception: {}", result.messages.back());
    return result;
  }
  bool any_known = false;
  for (const auto& q : result.queries) {
    std::string why;
    if (text_encoder_->Encode(q, &why)) {
      any_known = true;
    }
  }
  if (!any_known) {
    result.messages.push_back("no query has a known colour or object word (asked: " + [&] {
      std::string all;
      for (const auto& q : result.queries) all += (all.empty() ? "'" : ", '") + q + "'";
      return all;
    }() + ")");
    Log().warn("perception: {}", result.messages.back());
    result.not_found = result.queries;
    return result;
  }

  auto start = std::chrono::steady_clock::now();
  result.segmentation = SegmentFrame(frame, options_.segmentation);
  result.timings.segmentation_ms = MillisecondsSince(start);
  if (!result.segmentation.message.empty()) {
    result.messages.push_back(result.segmentation.message);
    Log().warn("perception: {}", result.segmentation.message);
  }

  start = std::chrono::steady_clock::now();
  result.measurements = MeasureCandidates(frame, result.segmentation);
  result.timings.localisation_ms = MillisecondsSince(start);

  start = std::chrono::steady_clock::now();
  std::vector<FeatureVector> features;
  features.reserve(result.segmentation.candidates.size());
  for (size_t i = 0; i < result.segmentation.candidates.size(); ++i) {
    features.push_back(image_encoder_->Encode(frame, result.segmentation.candidates[i], result.measurements[i]));
    const CandidateMeasurement& m = result.measurements[i];
    Log().debug("perception: candidate {}: {} px, centre ({:.3f}, {:.3f}, {:.3f}) m, size {:.3f} x {:.3f} x {:.3f} m, "
                "roundness {:.2f}, Lab ({:.1f}, {:.1f}, {:.1f})",
                i, m.pixels, m.centre.x(), m.centre.y(), m.centre.z(), m.size.x(), m.size.y(), m.size.z(),
                m.roundness, m.colour[0], m.colour[1], m.colour[2]);
  }
  result.matches = Recognise(result.queries, features, *text_encoder_, options_.recognition);
  result.timings.recognition_ms = MillisecondsSince(start);

  for (const QueryMatch& match : result.matches) {
    if (match.candidate < 0) {
      result.not_found.push_back(match.query);
      if (!match.message.empty() && result.segmentation.message.empty()) result.messages.push_back(match.message);
      continue;
    }
    const CandidateMeasurement& m = result.measurements[match.candidate];
    PerceivedObject object;
    object.name = match.query;
    object.centre = m.centre;
    object.size = m.size;
    object.yaw = m.yaw;
    object.score = match.score;
    object.similarity = match.similarity;
    object.candidate = match.candidate;
    result.objects.push_back(object);
  }
  return result;
}

Vec3 TrueObjectSize(const sim::SceneState& state, int object) {
  const sim::ObjectInfo& info = state.model().objects().at(object);
  const Eigen::Matrix3d r = state.ObjectPose(object).orientation.toRotationMatrix();
  Vec3 extent;
  if (std::abs(r(2, 2)) > 0.99) {
    extent = info.extents;  // upright (or upside down): footprint from the object's own x, y
  } else {
    extent = r.cwiseAbs() * info.extents;  // world-axis-aligned box of a tilted object
  }
  return Vec3(std::max(extent.x(), extent.y()), std::min(extent.x(), extent.y()), extent.z());
}

PerceptionResult PerceiveOracle(const sim::SceneState& state, const std::vector<std::string>& queries) {
  PerceptionResult result;
  result.mode = PerceptionMode::kOracle;
  result.queries = NormaliseQueries(queries);
  if (result.queries.empty()) {
    result.messages.push_back("empty query list: name at least one object, e.g. \"red cube, beer can\"");
    return result;
  }
  const sim::SceneModel& scene = state.model();
  for (const auto& q : result.queries) {
    const std::optional<int> index = scene.FindObject(q);
    if (!index || state.ObjectPose(*index).position.z() < scene.table_top_z()) {
      result.not_found.push_back(q);
      continue;
    }
    const sim::BodyPose pose = state.ObjectPose(*index);
    const sim::ObjectInfo& info = scene.objects()[*index];
    PerceivedObject object;
    object.name = q;
    object.centre = pose.position;
    object.size = TrueObjectSize(state, *index);
    const Eigen::Matrix3d r = pose.orientation.toRotationMatrix();
    const Vec3 length_axis = info.extents.x() >= info.extents.y() ? Vec3(r.col(0)) : Vec3(r.col(1));
    double yaw = std::atan2(length_axis.y(), length_axis.x());
    if (yaw < 0) yaw += kPi;
    if (yaw >= kPi) yaw -= kPi;
    object.yaw = yaw;
    result.objects.push_back(object);
  }
  return result;
}

}  // namespace kecra::perception
