#include "kecra/perception/description.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "kecra/perception/localisation.hpp"

namespace kecra::perception {
namespace {

// Fixed three decimals (millimetres), never "-0.000".
std::string Metres(double value) {
  double rounded = std::round(value * 1000.0) / 1000.0;
  if (rounded == 0.0) rounded = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", rounded);
  return buf;
}

std::string Point(const Vec3& p) { return "(" + Metres(p.x()) + ", " + Metres(p.y()) + ", " + Metres(p.z()) + ")"; }

}  // namespace

std::string DescribeEnvironment(const sim::SceneModel& scene, const PerceptionResult& result) {
  std::string text = std::string("Environment (") + PerceptionModeLabel(result.mode) + "):\n";
  for (const PerceivedObject& object : result.objects) {
    const Vec3 left = PointInBase(scene, sim::ArmSide::kLeft, object.centre);
    const Vec3 right = PointInBase(scene, sim::ArmSide::kRight, object.centre);
    text += "- The " + object.name + " is " + Metres(object.size.x()) + " m long, " + Metres(object.size.y()) +
            " m wide and " + Metres(object.size.z()) + " m high; its centre is at " + Point(left) +
            " m in the left arm's base frame and at " + Point(right) + " m in the right arm's base frame.\n";
  }
  for (const std::string& name : result.not_found) text += "- The " + name + " was not found.\n";
  if (result.objects.empty() && result.not_found.empty()) text += "- No object was asked for.\n";
  return text;
}

}  // namespace kecra::perception
