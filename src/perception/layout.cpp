#include "kecra/perception/layout.hpp"

#include <cmath>
#include <random>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/stable_hash.hpp"

namespace kecra::perception {
namespace {

constexpr double kMinSeparationM = 0.08;

// Uniform in [lo, hi) from the top 53 bits of a 64-bit draw (the same on every standard library).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  const double unit = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * unit;
}

int RequireObject(const sim::SceneModel& scene, const std::string& name) {
  const std::optional<int> index = scene.FindObject(name);
  if (!index) throw InputError("the scene has no object named '" + name + "'");
  return *index;
}

// Table top extent in world x and y, m: {x_min, x_max, y_min, y_max}.
std::array<double, 4> TableBounds(const sim::SceneModel& scene) {
  const mjModel* m = scene.mj();
  const int g = scene.table_geom();
  const double* pos = m->geom_pos + 3 * g;
  const double* size = m->geom_size + 3 * g;
  return {pos[0] - size[0], pos[0] + size[0], pos[1] - size[1], pos[1] + size[1]};
}

}  // namespace

Placement OnTable(const sim::SceneModel& scene, int object, double x, double y) {
  const sim::ObjectInfo& info = scene.objects().at(object);
  return {object, Vec3(x, y, scene.table_top_z() + info.extents.z() / 2.0)};
}

std::vector<Placement> RandomCubeLayout(const sim::SceneModel& scene, std::uint64_t seed) {
  struct Zone {
    const char* name;
    double y_min, y_max;
  };
  const Zone zones[] = {{"red cube", -0.55, -0.25}, {"blue cube", -0.55, -0.25},
                        {"green cube", 0.25, 0.55}, {"purple cube", 0.25, 0.55}};
  std::mt19937_64 rng(SeedFor(seed, "perception/cube-layout"));
  std::vector<Placement> layout;
  for (const Zone& zone : zones) {
    const int object = RequireObject(scene, zone.name);
    bool placed = false;
    for (int attempt = 0; attempt < 1000 && !placed; ++attempt) {
      const double x = Uniform(rng, 0.4, 0.75), y = Uniform(rng, zone.y_min, zone.y_max);
      bool clear = true;
      for (const Placement& p : layout) clear = clear && std::hypot(p.position.x() - x, p.position.y() - y) >= kMinSeparationM;
      if (clear) {
        layout.push_back(OnTable(scene, object, x, y));
        placed = true;
      }
    }
    if (!placed) throw Error(std::string("no free spot for the ") + zone.name + " after 1000 draws (seed " + std::to_string(seed) + ")");
  }
  return layout;
}

Placement ParsePlacement(const sim::SceneModel& scene, std::string_view text) {
  const std::string s(text);
  const size_t eq = s.find('=');
  const size_t comma = s.find(',', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || comma == std::string::npos || eq == 0) {
    throw InputError("placement '" + s + "' must look like NAME=x,y (world metres), e.g. beer_can=0.6,0.1");
  }
  const std::string name = s.substr(0, eq);
  double x = 0, y = 0;
  try {
    size_t used_x = 0, used_y = 0;
    const std::string xs = s.substr(eq + 1, comma - eq - 1), ys = s.substr(comma + 1);
    x = std::stod(xs, &used_x);
    y = std::stod(ys, &used_y);
    if (used_x != xs.size() || used_y != ys.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError("placement '" + s + "': x and y must be numbers in metres");
  }
  std::optional<int> index = scene.FindObject(name);
  if (!index) {
    std::string underscored = name;
    for (char& c : underscored) c = c == ' ' ? '_' : c;
    index = scene.FindObject(underscored);
  }
  if (!index) throw InputError("placement '" + s + "': the scene has no object named '" + name + "'");
  const auto bounds = TableBounds(scene);
  if (!(x >= bounds[0] && x <= bounds[1] && y >= bounds[2] && y <= bounds[3])) {
    std::ostringstream msg;
    msg << "placement '" << s << "': (" << x << ", " << y << ") is off the table (x in [" << bounds[0] << ", "
        << bounds[1] << "], y in [" << bounds[2] << ", " << bounds[3] << "])";
    throw InputError(msg.str());
  }
  return OnTable(scene, *index, x, y);
}

void ApplyPlacements(sim::SceneState& state, const std::vector<Placement>& placements) {
  for (const Placement& p : placements) state.SetObjectPose(p.object, p.position);
}

}  // namespace kecra::perception
