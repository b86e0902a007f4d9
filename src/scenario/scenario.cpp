#include "kecra/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <random>
#include <set>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/stable_hash.hpp"

namespace kecra::scenario {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ", ";
    out += items[i];
  }
  return out;
}

std::string Display(const std::string& body_name) {
  std::string out = body_name;
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

std::string Cm(double metres) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << metres * 100.0;
  return out.str();
}

// What a YAML node is, for messages: its text if scalar, else its kind.
std::string Shown(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
      return "nothing (null)";
    default:
      return "an undefined value";
  }
}

// Table top rectangle from the model (the table is a box geom of the world body), m.
struct TableRect {
  double x_min, x_max, y_min, y_max;
};

TableRect TableOf(const sim::SceneModel& scene) {
  const mjModel* m = scene.mj();
  const int g = scene.table_geom();
  const mjtNum* pos = m->geom_pos + 3 * g;
  const mjtNum* size = m->geom_size + 3 * g;
  return {pos[0] - size[0], pos[0] + size[0], pos[1] - size[1], pos[1] + size[1]};
}

// The strict reader of one scenario file: every failure names FILE:LINE:COLUMN.
class Reader {
 public:
  explicit Reader(std::filesystem::path path) : path_(std::move(path)) {}

  const std::filesystem::path& path() const { return path_; }

  // Reads and parses the file; YAML syntax errors become InputErrors with their position.
  YAML::Node Parse() const {
    std::ifstream in(path_);
    if (!in) {
      throw InputError(path_.string() + ": cannot open the scenario file; expected a readable YAML file");
    }
    std::stringstream text;
    text << in.rdbuf();
    YAML::Node root;
    try {
      root = YAML::Load(text.str());
    } catch (const YAML::ParserException& e) {
      throw InputError(path_.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                       std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg +
                       "; expected well-formed YAML");
    }
    if (!root.IsMap()) {
      throw InputError(path_.string() + ":1:1: the scenario is " + Shown(root) +
                       "; expected a map with keys name, description, scene, goal, ...");
    }
    return root;
  }

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& what, const std::string& expected) const {
    const YAML::Mark mark = at.Mark();
    std::ostringstream out;
    out << path_.string() << ':' << std::max(mark.line, 0) + 1 << ':' << std::max(mark.column, 0) + 1 << ": "
        << what << "; expected " << expected;
    throw InputError(out.str());
  }

  // Checks that `map` is a map whose keys are all in `allowed`, without duplicates.
  void CheckKeys(const YAML::Node& map, const std::string& context, const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) Fail(map, context + " is " + Shown(map), "a map with keys " + Join(allowed));
    std::set<std::string> seen;
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) Fail(kv.first, "a key of " + context + " is " + Shown(kv.first), "a plain key");
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        Fail(kv.first, "unknown key '" + key + "' in " + context, "one of " + Join(allowed));
      }
      if (!seen.insert(key).second) Fail(kv.first, "duplicate key '" + key + "' in " + context, "each key once");
    }
  }

  // The value under a required key.
  YAML::Node Required(const YAML::Node& map, const std::string& key, const std::string& context,
                      const std::string& expected) const {
    YAML::Node value = map[key];
    if (!value.IsDefined()) Fail(map, "missing required key '" + key + "' in " + context, expected);
    return value;
  }

  std::string String(const YAML::Node& node, const std::string& context) const {
    if (!node.IsScalar()) Fail(node, context + " is " + Shown(node), "a string");
    return node.Scalar();
  }

  double Number(const YAML::Node& node, const std::string& context) const {
    if (!node.IsScalar()) Fail(node, context + " is " + Shown(node), "a number");
    const std::string& text = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
      Fail(node, context + " is '" + text + "', not a number", "a finite number");
    }
    return value;
  }

  double NonNegative(const YAML::Node& node, const std::string& context) const {
    const double value = Number(node, context);
    if (value < 0) Fail(node, context + " is negative (" + node.Scalar() + ")", "a number >= 0");
    return value;
  }

  long Integer(const YAML::Node& node, const std::string& context, long min, long max) const {
    if (!node.IsScalar()) Fail(node, context + " is " + Shown(node), "an integer");
    const std::string& text = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
      Fail(node, context + " is '" + text + "', not an integer", "an integer");
    }
    if (value < min || value > max) {
      Fail(node, context + " is " + text + ", out of range",
           "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return value;
  }

  // A list of 2 numbers [x, y] (when allow_2d) or 3 numbers [x, y, z]; z is NaN when absent.
  Vec3 Point(const YAML::Node& node, const std::string& context, bool allow_2d) const {
    const std::string expected = allow_2d ? "a list [x, y] or [x, y, z] of numbers (m)" : "a list [x, y, z] of numbers (m)";
    if (!node.IsSequence() || node.size() > 3 || node.size() < (allow_2d ? 2u : 3u)) {
      Fail(node, context + " is " + (node.IsSequence() ? "a list of " + std::to_string(node.size()) + " values" : Shown(node)), expected);
    }
    Vec3 p(0, 0, std::nan(""));
    for (std::size_t i = 0; i < node.size(); ++i) p[static_cast<int>(i)] = Number(node[i], context + "[" + std::to_string(i) + "]");
    return p;
  }

  // A list [lo, hi] of numbers with lo <= hi.
  std::pair<double, double> Range(const YAML::Node& node, const std::string& context) const {
    if (!node.IsSequence() || node.size() != 2) Fail(node, context + " is " + Shown(node), "a list [min, max] of numbers (m)");
    const double lo = Number(node[0], context + "[0]");
    const double hi = Number(node[1], context + "[1]");
    if (lo > hi) Fail(node, context + " has min " + node[0].Scalar() + " > max " + node[1].Scalar(), "min <= max");
    return {lo, hi};
  }

  // An object name (body or display name), resolved to its index in scene.objects().
  int Object(const YAML::Node& node, const std::string& context, const sim::SceneModel& scene) const {
    const std::string name = String(node, context);
    const auto index = scene.FindObject(name);
    if (!index) {
      std::vector<std::string> names;
      for (const auto& obj : scene.objects()) names.push_back(obj.name);
      Fail(node, "unknown object '" + name + "' in " + context, "one of " + Join(names) + " (or their display names)");
    }
    return *index;
  }

 private:
  std::filesystem::path path_;
};

std::filesystem::path ModelPathFrom(const Reader& reader, const YAML::Node& root) {
  const YAML::Node scene = root["scene"];
  std::string model = "mjcf/scene.xml";
  YAML::Node at;
  at.reset(root);  // (Node assignment would overwrite the node's content, so rebind with reset)
  if (scene.IsDefined() && scene.IsMap() && scene["model"].IsDefined()) {
    at.reset(scene["model"]);
    model = reader.String(at, "scene.model");
  }
  std::filesystem::path path = model;
  if (path.is_relative()) path = AssetPath(path);
  if (!std::filesystem::is_regular_file(path)) {
    reader.Fail(at, "scene.model '" + model + "' does not exist (" + path.string() + ")",
                "an MJCF file relative to assets/, e.g. mjcf/scene.xml");
  }
  return path;
}

Randomization ParseRandomization(const Reader& r, const YAML::Node& node) {
  Randomization out;
  out.zones = {{"right", 0.40, 0.75, -0.55, -0.25}, {"left", 0.40, 0.75, 0.25, 0.55}};
  if (node.IsNull()) return out;
  r.CheckKeys(node, "scene.randomize", {"seed_offset", "jitter", "min_separation", "zones", "max_tries"});
  if (node["seed_offset"]) {
    out.seed_offset = static_cast<std::uint64_t>(r.Integer(node["seed_offset"], "scene.randomize.seed_offset", 0, 1L << 62));
  }
  if (node["jitter"]) out.jitter = r.NonNegative(node["jitter"], "scene.randomize.jitter");
  if (node["min_separation"]) out.min_separation = r.NonNegative(node["min_separation"], "scene.randomize.min_separation");
  if (node["max_tries"]) out.max_tries = static_cast<int>(r.Integer(node["max_tries"], "scene.randomize.max_tries", 1, 1000000));
  if (const YAML::Node zones = node["zones"]) {
    if (!zones.IsMap() || zones.size() == 0) r.Fail(zones, "scene.randomize.zones is " + Shown(zones), "a map of zone name -> {x: [min, max], y: [min, max]}");
    out.zones.clear();
    for (const auto& kv : zones) {
      const std::string name = r.String(kv.first, "a zone name");
      const std::string context = "scene.randomize.zones." + name;
      const YAML::Node value = kv.second;
      r.CheckKeys(value, context, {"x", "y"});
      const auto x = r.Range(r.Required(value, "x", context, "x: [min, max] (m)"), context + ".x");
      const auto y = r.Range(r.Required(value, "y", context, "y: [min, max] (m)"), context + ".y");
      out.zones.push_back({name, x.first, x.second, y.first, y.second});
    }
  }
  return out;
}

// Checks that two objects of a relational predicate differ.
void CheckDistinct(const Reader& r, const YAML::Node& at, const std::string& context, const std::string& a,
                   const std::string& b) {
  if (a == b) r.Fail(at, context + " relates " + Display(a) + " to itself", "two different objects");
}

Predicate ParsePredicate(const Reader& r, const YAML::Node& item, int index, const sim::SceneModel& scene) {
  const std::string where = "goal[" + std::to_string(index) + "]";
  static const std::vector<std::string> kKinds = {"on_top", "left_of", "right_of", "in_front_of", "behind",
                                                  "at", "stacked", "upright", "on_table"};
  if (!item.IsMap() || item.size() != 1) {
    r.Fail(item, where + " is " + (item.IsMap() ? "a map of " + std::to_string(item.size()) + " keys" : Shown(item)),
           "a one-key map such as '- on_top: {object: red_cube, reference: blue_cube}' with the key one of " + Join(kKinds));
  }
  const auto kv = *item.begin();
  const std::string kind = r.String(kv.first, where);
  const YAML::Node body = kv.second;
  const std::string context = where + "." + kind;
  Predicate p;
  p.line = kv.first.Mark().line + 1;
  auto name_of = [&](const YAML::Node& n, const std::string& key) {
    return scene.objects()[r.Object(n, context + "." + key, scene)].name;
  };
  auto object = [&]() { return name_of(r.Required(body, "object", context, "object: <name>"), "object"); };
  auto reference = [&]() { return name_of(r.Required(body, "reference", context, "reference: <name>"), "reference"); };
  auto opt = [&](const std::string& key, double fallback) {
    return body[key] ? r.NonNegative(body[key], context + "." + key) : fallback;
  };

  if (kind == "on_top") {
    r.CheckKeys(body, context, {"object", "reference", "tolerance", "vertical_tolerance"});
    p.kind = PredicateKind::kOnTop;
    p.objects = {object()};
    p.reference = reference();
    CheckDistinct(r, body, context, p.objects[0], p.reference);
    p.tolerance = opt("tolerance", 0.015);
    p.vertical_tolerance = opt("vertical_tolerance", p.tolerance);
  } else if (kind == "left_of" || kind == "right_of" || kind == "in_front_of" || kind == "behind") {
    r.CheckKeys(body, context, {"object", "reference", "frame", "min", "max", "lateral_tolerance"});
    p.kind = kind == "left_of" ? PredicateKind::kLeftOf
             : kind == "right_of" ? PredicateKind::kRightOf
             : kind == "in_front_of" ? PredicateKind::kInFrontOf
                                     : PredicateKind::kBehind;
    p.objects = {object()};
    p.reference = reference();
    CheckDistinct(r, body, context, p.objects[0], p.reference);
    if (const YAML::Node frame = body["frame"]) {
      const std::string f = r.String(frame, context + ".frame");
      if (f == "world") p.frame = Frame::kWorld;
      else if (f == "left_arm") p.frame = Frame::kLeftArm;
      else if (f == "right_arm") p.frame = Frame::kRightArm;
      else if (f == "camera") p.frame = Frame::kCamera;
      else r.Fail(frame, "unknown frame '" + f + "' in " + context, "one of world, left_arm, right_arm, camera");
    }
    p.min = opt("min", 0.0);
    p.max = opt("max", std::numeric_limits<double>::infinity());
    if (p.min > p.max) {
      r.Fail(body["max"], context + " has min " + body["min"].Scalar() + " > max " + body["max"].Scalar(), "min <= max (m)");
    }
    p.lateral_tolerance = opt("lateral_tolerance", 0.05);
  } else if (kind == "at") {
    r.CheckKeys(body, context, {"object", "position", "tolerance"});
    p.kind = PredicateKind::kAt;
    p.objects = {object()};
    p.position = r.Point(r.Required(body, "position", context, "position: [x, y] or [x, y, z] (m, world)"),
                         context + ".position", true);
    if (std::isnan(p.position.z())) p.position.z() = RestingZ(scene, *scene.FindObject(p.objects[0]));
    p.tolerance = opt("tolerance", 0.02);
  } else if (kind == "stacked") {
    r.CheckKeys(body, context, {"objects", "tolerance", "vertical_tolerance"});
    p.kind = PredicateKind::kStacked;
    const YAML::Node list = r.Required(body, "objects", context, "objects: [bottom, ..., top]");
    if (!list.IsSequence() || list.size() < 2) {
      r.Fail(list, context + ".objects is " + Shown(list) + (list.IsSequence() ? " of " + std::to_string(list.size()) : ""),
             "a list of at least two objects, bottom first");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string name = name_of(list[i], "objects[" + std::to_string(i) + "]");
      if (std::find(p.objects.begin(), p.objects.end(), name) != p.objects.end()) {
        r.Fail(list[i], context + ".objects names " + Display(name) + " twice", "each object once");
      }
      p.objects.push_back(name);
    }
    p.tolerance = opt("tolerance", 0.015);
    p.vertical_tolerance = opt("vertical_tolerance", p.tolerance);
  } else if (kind == "upright") {
    r.CheckKeys(body, context, {"object", "tolerance_deg"});
    p.kind = PredicateKind::kUpright;
    p.objects = {object()};
    const double deg = opt("tolerance_deg", 10.0);
    if (deg > 180.0) r.Fail(body["tolerance_deg"], context + ".tolerance_deg is " + body["tolerance_deg"].Scalar(), "degrees in [0, 180]");
    p.tolerance = deg * kPi / 180.0;
  } else if (kind == "on_table") {
    r.CheckKeys(body, context, {"object", "tolerance"});
    p.kind = PredicateKind::kOnTable;
    p.objects = {object()};
    p.tolerance = opt("tolerance", 0.01);
  } else {
    r.Fail(kv.first, "unknown predicate '" + kind + "' in " + where, "one of " + Join(kKinds));
  }
  return p;
}

Perturbation ParsePerturbation(const Reader& r, const YAML::Node& item, int index, const sim::SceneModel& scene) {
  const std::string where = "perturbations[" + std::to_string(index) + "]";
  if (!item.IsMap() || item.size() != 1) {
    r.Fail(item, where + " is " + Shown(item), "a one-key map such as '- slip: {object: red_cube, during_pose: 3}'");
  }
  const auto kv = *item.begin();
  const std::string kind = r.String(kv.first, where);
  if (kind != "slip") r.Fail(kv.first, "unknown perturbation '" + kind + "' in " + where, "slip");
  const std::string context = where + ".slip";
  const YAML::Node body = kv.second;
  r.CheckKeys(body, context, {"object", "during_pose", "at_time", "mode", "opening", "duration", "offset"});
  Perturbation p;
  p.kind = PerturbationKind::kSlip;
  p.line = kv.first.Mark().line + 1;
  p.object = scene.objects()[r.Object(r.Required(body, "object", context, "object: <name>"), context + ".object", scene)].name;
  if (body["during_pose"]) p.during_pose = static_cast<int>(r.Integer(body["during_pose"], context + ".during_pose", 1, 1000000));
  if (body["at_time"]) p.at_time = r.NonNegative(body["at_time"], context + ".at_time");
  if (p.during_pose.has_value() == p.at_time.has_value()) {
    r.Fail(body, context + (p.during_pose ? " has both during_pose and at_time" : " has neither during_pose nor at_time"),
           "exactly one of during_pose (1-based pose index) or at_time (s)");
  }
  if (const YAML::Node mode = body["mode"]) {
    const std::string m = r.String(mode, context + ".mode");
    if (m == "loosen") p.mode = SlipMode::kLoosen;
    else if (m == "displace") p.mode = SlipMode::kDisplace;
    else r.Fail(mode, "unknown slip mode '" + m + "' in " + context, "loosen or displace");
  }
  if (p.mode == SlipMode::kLoosen) {
    if (body["offset"]) r.Fail(body["offset"], context + ".offset given for mode loosen", "offset only with mode displace");
    if (body["opening"]) {
      p.opening = r.NonNegative(body["opening"], context + ".opening");
      if (p.opening > 1.0) r.Fail(body["opening"], context + ".opening is " + body["opening"].Scalar(), "an opening in [0, 1]");
    }
    if (body["duration"]) {
      p.duration = r.NonNegative(body["duration"], context + ".duration");
      if (p.duration <= 0) r.Fail(body["duration"], context + ".duration is 0", "a duration > 0 (s)");
    }
  } else {
    for (const char* key : {"opening", "duration"}) {
      if (body[key]) r.Fail(body[key], context + "." + key + " given for mode displace", std::string(key) + " only with mode loosen");
    }
    p.offset = r.Point(r.Required(body, "offset", context, "offset: [dx, dy, dz] (m, world) with mode displace"),
                       context + ".offset", false);
  }
  return p;
}

// Uniform double in [lo, hi) from 53 bits of the generator (portable, unlike the distributions).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

bool Zone::Contains(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }

const char* PredicateKindName(PredicateKind kind) {
  switch (kind) {
    case PredicateKind::kOnTop: return "on_top";
    case PredicateKind::kLeftOf: return "left_of";
    case PredicateKind::kRightOf: return "right_of";
    case PredicateKind::kInFrontOf: return "in_front_of";
    case PredicateKind::kBehind: return "behind";
    case PredicateKind::kAt: return "at";
    case PredicateKind::kStacked: return "stacked";
    case PredicateKind::kUpright: return "upright";
    case PredicateKind::kOnTable: return "on_table";
  }
  return "?";
}

const char* FrameName(Frame frame) {
  switch (frame) {
    case Frame::kWorld: return "world";
    case Frame::kLeftArm: return "left_arm";
    case Frame::kRightArm: return "right_arm";
    case Frame::kCamera: return "camera";
  }
  return "?";
}

std::string Predicate::Describe() const {
  const std::string subject = objects.empty() ? std::string("?") : Display(objects[0]);
  switch (kind) {
    case PredicateKind::kOnTop:
      return subject + " on top of " + Display(reference) + " (tolerance " + Cm(tolerance) + " cm)";
    case PredicateKind::kLeftOf:
    case PredicateKind::kRightOf:
    case PredicateKind::kInFrontOf:
    case PredicateKind::kBehind: {
      const char* word = kind == PredicateKind::kLeftOf ? "left of" : kind == PredicateKind::kRightOf ? "right of"
                         : kind == PredicateKind::kInFrontOf ? "in front of" : "behind";
      std::string range = Cm(min) + "-" + (std::isinf(max) ? std::string("any") : Cm(max)) + " cm";
      return subject + " " + word + " " + Display(reference) + " in the " + FrameName(frame) + " frame, " + range +
             " away (lateral tolerance " + Cm(lateral_tolerance) + " cm)";
    }
    case PredicateKind::kAt:
      return subject + " at (" + Cm(position.x()) + ", " + Cm(position.y()) + ", " + Cm(position.z()) +
             ") cm (tolerance " + Cm(tolerance) + " cm)";
    case PredicateKind::kStacked: {
      std::vector<std::string> names;
      for (const auto& o : objects) names.push_back(Display(o));
      return "stack of " + Join(names) + ", bottom first (tolerance " + Cm(tolerance) + " cm)";
    }
    case PredicateKind::kUpright: {
      std::ostringstream out;
      out << subject << " upright (tolerance " << std::fixed << std::setprecision(1) << tolerance * 180.0 / kPi << " deg)";
      return out.str();
    }
    case PredicateKind::kOnTable:
      return subject + " on the table";
  }
  return "?";
}

std::filesystem::path ScenarioModelPath(const std::filesystem::path& path) {
  const Reader reader(path);
  return ModelPathFrom(reader, reader.Parse());
}

Scenario LoadScenario(const std::filesystem::path& path, const sim::SceneModel& scene) {
  const Reader r(path);
  const YAML::Node root = r.Parse();
  r.CheckKeys(root, "the scenario", {"name", "description", "scene", "goal", "perturbations", "step_cap"});
  Scenario s;
  s.path = path;
  s.name = r.String(r.Required(root, "name", "the scenario", "name: <scenario name>"), "name");
  if (s.name.empty()) r.Fail(root["name"], "name is empty", "a non-empty scenario name");
  if (root["description"]) s.description = r.String(root["description"], "description");
  s.model_path = ModelPathFrom(r, root);

  if (const YAML::Node sc = root["scene"]) {
    r.CheckKeys(sc, "scene", {"model", "camera", "objects", "randomize"});
    if (const YAML::Node cam = sc["camera"]) {
      r.CheckKeys(cam, "scene.camera", {"width", "height"});
      if (cam["width"]) s.width = static_cast<int>(r.Integer(cam["width"], "scene.camera.width", 16, 8192));
      if (cam["height"]) s.height = static_cast<int>(r.Integer(cam["height"], "scene.camera.height", 16, 8192));
    }
    if (const YAML::Node objects = sc["objects"]; objects && !objects.IsNull()) {
      if (!objects.IsMap()) r.Fail(objects, "scene.objects is " + Shown(objects), "a map of object name -> {position: [x, y], yaw: rad}");
      const TableRect table = TableOf(scene);
      for (const auto& kv : objects) {
        const int index = r.Object(kv.first, "scene.objects", scene);
        const std::string& name = scene.objects()[index].name;
        const std::string context = "scene.objects." + kv.first.Scalar();
        for (const auto& placed : s.layout) {
          if (placed.object == name) r.Fail(kv.first, "scene.objects lists " + Display(name) + " twice", "each object once");
        }
        const YAML::Node value = kv.second;
        r.CheckKeys(value, context, {"position", "yaw"});
        Placement p;
        p.object = name;
        const YAML::Node pos = r.Required(value, "position", context, "position: [x, y] or [x, y, z] (m, world)");
        p.position = r.Point(pos, context + ".position", true);
        if (std::isnan(p.position.z())) p.position.z() = RestingZ(scene, index);
        if (p.position.x() < table.x_min || p.position.x() > table.x_max || p.position.y() < table.y_min ||
            p.position.y() > table.y_max) {
          r.Fail(pos, context + ".position (" + Cm(p.position.x()) + ", " + Cm(p.position.y()) + ") cm is off the table",
                 "x in [" + Cm(table.x_min) + ", " + Cm(table.x_max) + "] cm, y in [" + Cm(table.y_min) + ", " +
                     Cm(table.y_max) + "] cm");
        }
        if (value["yaw"]) p.yaw = r.Number(value["yaw"], context + ".yaw");
        s.layout.push_back(p);
      }
    }
    if (const YAML::Node rnd = sc["randomize"]) s.randomize = ParseRandomization(r, rnd);
  }

  const YAML::Node goal = r.Required(root, "goal", "the scenario", "goal: a list of predicates");
  if (!goal.IsSequence() || goal.size() == 0) r.Fail(goal, "goal is " + Shown(goal), "a non-empty list of predicates");
  for (std::size_t i = 0; i < goal.size(); ++i) s.goal.push_back(ParsePredicate(r, goal[i], static_cast<int>(i), scene));

  if (const YAML::Node perts = root["perturbations"]; perts && !perts.IsNull()) {
    if (!perts.IsSequence()) r.Fail(perts, "perturbations is " + Shown(perts), "a list of perturbations");
    for (std::size_t i = 0; i < perts.size(); ++i) {
      s.perturbations.push_back(ParsePerturbation(r, perts[i], static_cast<int>(i), scene));
    }
  }
  if (root["step_cap"]) s.step_cap = static_cast<int>(r.Integer(root["step_cap"], "step_cap", 1, 1000));
  return s;
}

LoadedScenario LoadScenarioWithModel(const std::filesystem::path& path) {
  LoadedScenario out;
  out.model = sim::SceneModel::Load(ScenarioModelPath(path));
  out.scenario = LoadScenario(path, *out.model);
  return out;
}

std::filesystem::path ScenarioPath(const std::string& name) {
  std::filesystem::path file = name;
  if (file.extension() != ".yaml") file += ".yaml";
  return DataDir() / "scenarios" / file;
}

Vec3 KeyframePosition(const sim::SceneModel& scene, int object) {
  const mjModel* m = scene.mj();
  const int adr = scene.objects().at(static_cast<std::size_t>(object)).qpos_adr;
  const mjtNum* q = scene.ready_key() >= 0 ? m->key_qpos + m->nq * scene.ready_key() + adr : m->qpos0 + adr;
  return Vec3(q[0], q[1], q[2]);
}

double RestingZ(const sim::SceneModel& scene, int object) {
  return scene.table_top_z() + 0.5 * scene.objects().at(static_cast<std::size_t>(object)).extents.z();
}

std::vector<Placement> SampleLayout(const Scenario& scenario, const sim::SceneModel& scene, std::uint64_t seed) {
  // The default layout: listed objects, then unlisted ones whose keyframe placement is on the table.
  std::vector<Placement> layout = scenario.layout;
  const TableRect table = TableOf(scene);
  for (std::size_t i = 0; i < scene.objects().size(); ++i) {
    const std::string& name = scene.objects()[i].name;
    const bool listed = std::any_of(layout.begin(), layout.end(), [&](const Placement& p) { return p.object == name; });
    if (listed) continue;
    const Vec3 key = KeyframePosition(scene, static_cast<int>(i));
    const bool on_table = std::abs(key.z() - RestingZ(scene, static_cast<int>(i))) < 0.01 && key.x() >= table.x_min &&
                          key.x() <= table.x_max && key.y() >= table.y_min && key.y() <= table.y_max;
    if (on_table) layout.push_back({name, key, 0.0});
  }
  if (!scenario.randomize) return layout;

  const Randomization& rnd = *scenario.randomize;
  std::vector<const Zone*> zone_of(layout.size(), nullptr);
  for (std::size_t i = 0; i < layout.size(); ++i) {
    for (const Zone& zone : rnd.zones) {
      if (zone.Contains(layout[i].position.x(), layout[i].position.y())) {
        zone_of[i] = &zone;
        break;
      }
    }
  }
  std::mt19937_64 rng(SeedFor(HashCombine(seed, rnd.seed_offset), "scenario/layout/" + scenario.name));
  const double sep2 = rnd.min_separation * rnd.min_separation;
  constexpr int kRounds = 20;
  std::size_t failed = 0;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<Placement> out = layout;
    std::vector<bool> placed(layout.size());
    for (std::size_t i = 0; i < layout.size(); ++i) placed[i] = zone_of[i] == nullptr;  // fixed objects
    bool ok = true;
    for (std::size_t i = 0; i < layout.size() && ok; ++i) {
      if (zone_of[i] == nullptr) continue;
      ok = false;
      for (int attempt = 0; attempt < rnd.max_tries; ++attempt) {
        const double x = layout[i].position.x() + Uniform(rng, -rnd.jitter, rnd.jitter);
        const double y = layout[i].position.y() + Uniform(rng, -rnd.jitter, rnd.jitter);
        if (!zone_of[i]->Contains(x, y)) continue;
        bool clear = true;
        for (std::size_t j = 0; j < out.size() && clear; ++j) {
          if (j == i || !placed[j]) continue;
          const double dx = out[j].position.x() - x, dy = out[j].position.y() - y;
          clear = dx * dx + dy * dy >= sep2;
        }
        if (!clear) continue;
        out[i].position.x() = x;
        out[i].position.y() = y;
        placed[i] = true;
        ok = true;
        break;
      }
      if (!ok) failed = i;
    }
    if (ok) return out;
  }
  throw InputError(scenario.path.string() + ": cannot place " + Display(layout[failed].object) + " in zone '" +
                   zone_of[failed]->name + "' with jitter " + Cm(rnd.jitter) + " cm at least " +
                   Cm(rnd.min_separation) + " cm from every other object after " + std::to_string(kRounds) +
                   " x " + std::to_string(rnd.max_tries) +
                   " tries; expected a smaller min_separation, or a larger jitter or zone");
}

void ApplyLayout(const std::vector<Placement>& layout, const sim::SceneModel& scene, sim::SceneState& state) {
  for (const Placement& p : layout) {
    const auto index = scene.FindObject(p.object);
    if (!index) throw InputError("layout names object '" + p.object + "', which the scene lacks");
    state.SetObjectPose(*index, p.position, Quat(Eigen::AngleAxisd(p.yaw, Vec3::UnitZ())));
  }
  state.Forward();
}

}  // namespace kecra::scenario
