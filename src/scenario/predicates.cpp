#include "kecra/scenario/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/units.hpp"

namespace kecra::scenario {
namespace {

// An object's world pose and vertical half extent (from its shape and current tilt), m.
struct Solid {
  std::string name;  // display name
  Vec3 centre;
  Eigen::Matrix3d rotation;
  double half_z = 0.0;
  double bottom() const { return centre.z() - half_z; }
  double top() const { return centre.z() + half_z; }
};

Solid Look(const sim::SceneModel& scene, const sim::SceneState& state, int index) {
  const sim::ObjectInfo& info = scene.objects().at(static_cast<std::size_t>(index));
  const sim::BodyPose pose = state.ObjectPose(index);
  Solid s;
  s.name = info.display_name;
  s.centre = pose.position;
  s.rotation = pose.orientation.normalized().toRotationMatrix();
  const Eigen::Matrix3d& r = s.rotation;
  switch (info.shape) {
    case sim::ObjectShape::kBox:
      s.half_z = 0.5 * (std::abs(r(2, 0)) * info.extents.x() + std::abs(r(2, 1)) * info.extents.y() +
                        std::abs(r(2, 2)) * info.extents.z());
      break;
    case sim::ObjectShape::kCylinder: {
      const double c = std::abs(r(2, 2));
      s.half_z = 0.5 * c * info.extents.z() + 0.5 * info.extents.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
      break;
    }
    case sim::ObjectShape::kSphere:
      s.half_z = 0.5 * info.extents.x();
      break;
  }
  return s;
}

Vec3 Horizontal(const Vec3& v) {
  Vec3 h(v.x(), v.y(), 0.0);
  const double n = h.norm();
  return n > 1e-9 ? Vec3(h / n) : Vec3(Vec3::Zero());
}

// Horizontal unit vectors "forward" and "left" of a frame, in the world frame.
std::pair<Vec3, Vec3> FrameAxes(const sim::SceneModel& scene, const sim::SceneState& state, Frame frame) {
  switch (frame) {
    case Frame::kWorld:
      return {Vec3::UnitX(), Vec3::UnitY()};
    case Frame::kLeftArm:
    case Frame::kRightArm: {
      const auto side = frame == Frame::kLeftArm ? sim::ArmSide::kLeft : sim::ArmSide::kRight;
      const Eigen::Matrix3d r = scene.arm(side).world_from_base.linear();
      return {Horizontal(r.col(0)), Horizontal(r.col(1))};
    }
    case Frame::kCamera: {
      const int cam = scene.camera();
      if (cam < 0) throw InputError("a predicate uses the camera frame but the scene has no camera");
      const mjtNum* x = state.mj()->cam_xmat + 9 * cam;  // row-major; columns are the camera axes
      const Vec3 right = Horizontal(Vec3(x[0], x[3], x[6]));
      const Vec3 view = Horizontal(Vec3(-x[2], -x[5], -x[8]));  // the camera looks along −z
      // "In front" = toward the camera; "left" = image left.
      return {-view, -right};
    }
  }
  return {Vec3::UnitX(), Vec3::UnitY()};
}

int Resolve(const sim::SceneModel& scene, const std::string& name) {
  const auto index = scene.FindObject(name);
  if (!index) throw InputError("goal predicate names object '" + name + "', which the scene lacks");
  return *index;
}

}  // namespace

std::string GoalResult::Summary() const {
  std::string out;
  for (const PredicateResult& r : results) {
    if (r.holds) continue;
    if (!out.empty()) out += "\n";
    out += r.reason;
  }
  return out;
}

PredicateResult OnTop(const sim::SceneModel& scene, const sim::SceneState& state, int a, int b, double tolerance,
                      double vertical_tolerance) {
  const Solid top = Look(scene, state, a);
  const Solid base = Look(scene, state, b);
  const double horizontal = std::hypot(top.centre.x() - base.centre.x(), top.centre.y() - base.centre.y());
  const double gap = top.bottom() - base.top();
  PredicateResult r;
  r.holds = horizontal <= tolerance && std::abs(gap) <= vertical_tolerance;
  r.reason = top.name + " is " + Cm(horizontal) + " cm from " + base.name + "'s top centre, tolerance " +
             Cm(tolerance) + " cm; its bottom is " + Cm(std::abs(gap)) + " cm " + (gap >= 0 ? "above" : "below") +
             " " + base.name + "'s top, tolerance " + Cm(vertical_tolerance) + " cm";
  return r;
}

PredicateResult Directional(const sim::SceneModel& scene, const sim::SceneState& state, PredicateKind direction,
                            Frame frame, int a, int b, double min, double max, double lateral_tolerance) {
  const auto [forward, left] = FrameAxes(scene, state, frame);
  Vec3 u, v;
  const char* word = "";
  const char* opposite = "";
  switch (direction) {
    case PredicateKind::kLeftOf: u = left; v = forward; word = "left of"; opposite = "right of"; break;
    case PredicateKind::kRightOf: u = -left; v = forward; word = "right of"; opposite = "left of"; break;
    case PredicateKind::kInFrontOf: u = forward; v = left; word = "in front of"; opposite = "behind"; break;
    case PredicateKind::kBehind: u = -forward; v = left; word = "behind"; opposite = "in front of"; break;
    default:
      throw InputError(std::string("Directional() got the non-directional predicate ") + PredicateKindName(direction));
  }
  const Solid subject = Look(scene, state, a);
  const Solid reference = Look(scene, state, b);
  const Vec3 d = subject.centre - reference.centre;
  const double along = d.dot(u);
  const double across = std::abs(d.dot(v));
  PredicateResult r;
  r.holds = along >= min && along <= max && across <= lateral_tolerance;
  // On the wrong side the distance is said the way round it is: "8.0 cm right of (not left of)".
  const std::string where = along >= 0 ? Cm(along) + " cm " + word
                                       : Cm(-along) + " cm " + opposite + " (not " + word + ")";
  r.reason = subject.name + " is " + where + " " + reference.name + " in the " + FrameName(frame) +
             " frame, wanted " + Cm(min) + " to " + (std::isinf(max) ? std::string("any") : Cm(max)) + " cm " + word +
             "; " +
             Cm(across) + " cm off to the side, lateral tolerance " + Cm(lateral_tolerance) + " cm";
  return r;
}

PredicateResult At(const sim::SceneModel& scene, const sim::SceneState& state, int a, const Vec3& position,
                   double tolerance) {
  const Solid s = Look(scene, state, a);
  const double distance = (s.centre - position).norm();
  PredicateResult r;
  r.holds = distance <= tolerance;
  r.reason = s.name + " is " + Cm(distance) + " cm from (" + Cm(position.x()) + ", " + Cm(position.y()) + ", " +
             Cm(position.z()) + ") cm, tolerance " + Cm(tolerance) + " cm";
  return r;
}

PredicateResult Stacked(const sim::SceneModel& scene, const sim::SceneState& state, const std::vector<int>& objects,
                        double tolerance, double vertical_tolerance) {
  PredicateResult r;
  r.holds = true;
  for (std::size_t i = 1; i < objects.size(); ++i) {
    const PredicateResult pair = OnTop(scene, state, objects[i], objects[i - 1], tolerance, vertical_tolerance);
    r.holds = r.holds && pair.holds;
    if (!r.reason.empty()) r.reason += "; ";
    r.reason += (pair.holds ? "" : "NOT stacked: ") + pair.reason;
  }
  return r;
}

PredicateResult Upright(const sim::SceneModel& scene, const sim::SceneState& state, int a, double tolerance) {
  const Solid s = Look(scene, state, a);
  const double tilt = std::acos(std::clamp(s.rotation(2, 2), -1.0, 1.0));
  PredicateResult r;
  r.holds = tilt <= tolerance;
  r.reason = s.name + " is tilted " + Deg(tilt) + " deg from upright, tolerance " + Deg(tolerance) + " deg";
  return r;
}

PredicateResult OnTable(const sim::SceneModel& scene, const sim::SceneState& state, int a, double tolerance) {
  const Solid s = Look(scene, state, a);
  const int g = scene.table_geom();
  const mjData* d = state.mj();
  const mjtNum* xp = d->geom_xpos + 3 * g;
  const mjtNum* xm = d->geom_xmat + 9 * g;
  const mjtNum* size = scene.mj()->geom_size + 3 * g;
  const Eigen::Matrix3d rot = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(xm);
  const Vec3 local = rot.transpose() * (s.centre - Vec3(xp[0], xp[1], xp[2]));
  const bool inside = std::abs(local.x()) <= size[0] && std::abs(local.y()) <= size[1];
  const double gap = s.bottom() - scene.table_top_z();
  PredicateResult r;
  r.holds = inside && std::abs(gap) <= tolerance;
  r.reason = s.name + "'s bottom is " + Cm(std::abs(gap)) + " cm " + (gap >= 0 ? "above" : "below") +
             " the table top, tolerance " + Cm(tolerance) + " cm; its centre (" + Cm(s.centre.x()) + ", " +
             Cm(s.centre.y()) + ") cm is " + (inside ? "inside" : "outside") + " the table's extent";
  return r;
}

PredicateResult EvaluatePredicate(const Predicate& p, const sim::SceneModel& scene, const sim::SceneState& state) {
  if (p.objects.empty()) throw InputError(std::string("goal predicate ") + PredicateKindName(p.kind) + " names no object");
  const int a = Resolve(scene, p.objects[0]);
  switch (p.kind) {
    case PredicateKind::kOnTop:
      return OnTop(scene, state, a, Resolve(scene, p.reference), p.tolerance, p.vertical_tolerance);
    case PredicateKind::kLeftOf:
    case PredicateKind::kRightOf:
    case PredicateKind::kInFrontOf:
    case PredicateKind::kBehind:
      return Directional(scene, state, p.kind, p.frame, a, Resolve(scene, p.reference), p.min, p.max,
                         p.lateral_tolerance);
    case PredicateKind::kAt:
      return At(scene, state, a, p.position, p.tolerance);
    case PredicateKind::kStacked: {
      std::vector<int> indices;
      for (const std::string& name : p.objects) indices.push_back(Resolve(scene, name));
      return Stacked(scene, state, indices, p.tolerance, p.vertical_tolerance);
    }
    case PredicateKind::kUpright:
      return Upright(scene, state, a, p.tolerance);
    case PredicateKind::kOnTable:
      return OnTable(scene, state, a, p.tolerance);
  }
  throw InputError("unknown predicate kind");
}

GoalResult EvaluateGoal(const std::vector<Predicate>& goal, const sim::SceneModel& scene,
                        const sim::SceneState& state) {
  GoalResult out;
  for (const Predicate& p : goal) {
    out.results.push_back(EvaluatePredicate(p, scene, state));
    out.all_hold = out.all_hold && out.results.back().holds;
  }
  return out;
}

}  // namespace kecra::scenario
