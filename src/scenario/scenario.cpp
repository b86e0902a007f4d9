#include "kecra/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/stable_hash.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/units.hpp"
#include "kecra/core/yaml_reader.hpp"
#include "kecra/scenario/table1.hpp"

namespace kecra::scenario {
namespace {

// Seeds a zones layout is drawn with when its file is loaded (a family that cannot be drawn fails to load).
constexpr std::uint64_t kLoadCheckDraws = 8;
// How far a listed starting height may lie below an object's resting height (into the table), and
// above it (a stack, a drop), m.
constexpr double kPlacementSlackZ = 0.005;
constexpr double kMaxStartHeight = 0.5;
// The most predicates in a goal or a step.
constexpr std::size_t kMaxGoalPredicates = 64;

std::string Display(const std::string& body_name) {
  std::string out = body_name;
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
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

// The strict reader of one scenario file (every failure names FILE:LINE:COLUMN), with the
// scenario's own kinds of value.
class Reader : public YamlReader {
 public:
  explicit Reader(std::filesystem::path path)
      : YamlReader(std::move(path), "scenario", "name, description, scene, goal, ...") {}

  // A list of 2 numbers [x, y] (when allow_2d) or 3 numbers [x, y, z]; z is NaN when absent.
  Vec3 Point(const YAML::Node& node, const std::string& context, bool allow_2d) const {
    const std::string expected = allow_2d ? "a list [x, y] or [x, y, z] of numbers (m)" : "a list [x, y, z] of numbers (m)";
    if (!node.IsSequence() || node.size() > 3 || node.size() < (allow_2d ? 2u : 3u)) {
      Fail(node, context + " is " + (node.IsSequence() ? "a list of " + std::to_string(node.size()) + " values" : ShownYaml(node)), expected);
    }
    Vec3 p(0, 0, std::nan(""));
    for (std::size_t i = 0; i < node.size(); ++i) p[static_cast<int>(i)] = Number(node[i], context + "[" + std::to_string(i) + "]");
    return p;
  }

  // A list [lo, hi] of numbers with lo <= hi.
  std::pair<double, double> Range(const YAML::Node& node, const std::string& context) const {
    if (!node.IsSequence() || node.size() != 2) Fail(node, context + " is " + ShownYaml(node), "a list [min, max] of numbers (m)");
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

// Side constraints: a list of [object, object] pairs.
void ParseSides(const Reader& r, const YAML::Node& node, const std::string& context, bool same,
                const sim::SceneModel& scene, std::vector<SideConstraint>& out) {
  if (!node.IsSequence()) r.Fail(node, context + " is " + ShownYaml(node), "a list of [object, object] pairs");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node pair = node[i];
    const std::string where = context + "[" + std::to_string(i) + "]";
    if (!pair.IsSequence() || pair.size() != 2) r.Fail(pair, where + " is " + ShownYaml(pair), "a pair [object, object]");
    const std::string a = scene.objects()[r.Object(pair[0], where, scene)].name;
    const std::string b = scene.objects()[r.Object(pair[1], where, scene)].name;
    if (a == b) r.Fail(pair, where + " pairs " + Display(a) + " with itself", "two different objects");
    out.push_back({a, b, same, pair.Mark().line + 1});
  }
}

Randomization ParseRandomization(const Reader& r, const YAML::Node& node, const sim::SceneModel& scene) {
  Randomization out;
  out.zones = {{"right", 0.40, 0.75, -0.55, -0.25}, {"left", 0.40, 0.75, 0.25, 0.55}};
  if (node.IsNull()) return out;
  r.CheckKeys(node, "scene.randomize",
              {"seed_offset", "draw", "jitter", "min_separation", "zones", "max_tries", "same_side", "opposite_sides", "distractors"});
  if (const YAML::Node draw = node["draw"]) {
    const std::string name = r.String(draw, "scene.randomize.draw");
    const auto parsed = ValueOf(kLayoutDrawNames, name);
    if (!parsed) r.Fail(draw, "unknown layout draw '" + name + "' in scene.randomize.draw", NameList(kLayoutDrawNames));
    out.draw = *parsed;
  }
  if (out.draw != LayoutDraw::kZones) {
    for (const char* key : {"same_side", "opposite_sides", "distractors"}) {
      if (node[key]) r.Fail(node[key], std::string("scene.randomize.") + key + " given for a jitter draw", "draw: zones");
    }
  }
  if (node["same_side"]) ParseSides(r, node["same_side"], "scene.randomize.same_side", true, scene, out.sides);
  if (node["opposite_sides"]) ParseSides(r, node["opposite_sides"], "scene.randomize.opposite_sides", false, scene, out.sides);
  if (node["distractors"]) {
    out.distractors = r.NonNegative(node["distractors"], "scene.randomize.distractors");
    if (out.distractors > 1.0) r.Fail(node["distractors"], "scene.randomize.distractors is " + node["distractors"].Scalar(), "a probability in [0, 1]");
  }
  if (node["seed_offset"]) {
    out.seed_offset = static_cast<std::uint64_t>(r.Integer(node["seed_offset"], "scene.randomize.seed_offset", 0, 1L << 62));
  }
  if (node["jitter"]) out.jitter = r.NonNegative(node["jitter"], "scene.randomize.jitter");
  if (node["min_separation"]) out.min_separation = r.NonNegative(node["min_separation"], "scene.randomize.min_separation");
  if (node["max_tries"]) out.max_tries = static_cast<int>(r.Integer(node["max_tries"], "scene.randomize.max_tries", 1, 1000000));
  if (const YAML::Node zones = node["zones"]) {
    if (!zones.IsMap() || zones.size() == 0) r.Fail(zones, "scene.randomize.zones is " + ShownYaml(zones), "a map of zone name -> {x: [min, max], y: [min, max]}");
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

Predicate ParsePredicate(const Reader& r, const YAML::Node& item, int index, const sim::SceneModel& scene,
                         const std::string& list_name = "goal") {
  const std::string where = list_name + "[" + std::to_string(index) + "]";
  if (!item.IsMap() || item.size() != 1) {
    r.Fail(item, where + " is " + (item.IsMap() ? "a map of " + std::to_string(item.size()) + " keys" : ShownYaml(item)),
           "a one-key map such as '- on_top: {object: red_cube, reference: blue_cube}' with the key one of " + NameList(kPredicateKindNames, ", "));
  }
  const auto kv = *item.begin();
  const std::string kind = r.String(kv.first, where);
  const YAML::Node body = kv.second;
  const std::string context = where + "." + kind;
  Predicate p;
  p.line = kv.first.Mark().line + 1;
  p.column = kv.first.Mark().column + 1;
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
    p.kind = *ValueOf(kPredicateKindNames, kind);
    p.objects = {object()};
    p.reference = reference();
    CheckDistinct(r, body, context, p.objects[0], p.reference);
    if (const YAML::Node frame = body["frame"]) {
      const std::string f = r.String(frame, context + ".frame");
      const auto parsed = ValueOf(kFrameNames, f);
      if (!parsed) r.Fail(frame, "unknown frame '" + f + "' in " + context, "one of " + NameList(kFrameNames, ", "));
      p.frame = *parsed;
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
      r.Fail(list, context + ".objects is " + ShownYaml(list) + (list.IsSequence() ? " of " + std::to_string(list.size()) : ""),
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
    p.tolerance = Radians(deg);
  } else if (kind == "on_table") {
    r.CheckKeys(body, context, {"object", "tolerance"});
    p.kind = PredicateKind::kOnTable;
    p.objects = {object()};
    p.tolerance = opt("tolerance", 0.01);
  } else {
    r.Fail(kv.first, "unknown predicate '" + kind + "' in " + where, "one of " + NameList(kPredicateKindNames, ", "));
  }
  return p;
}

Perturbation ParsePerturbation(const Reader& r, const YAML::Node& item, int index, const sim::SceneModel& scene) {
  const std::string where = "perturbations[" + std::to_string(index) + "]";
  if (!item.IsMap() || item.size() != 1) {
    r.Fail(item, where + " is " + ShownYaml(item), "a one-key map such as '- slip: {object: red_cube, during_pose: 3}'");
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
    const auto parsed = ValueOf(kSlipModeNames, m);
    if (!parsed) r.Fail(mode, "unknown slip mode '" + m + "' in " + context, NameList(kSlipModeNames));
    p.mode = *parsed;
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

// A directional kind from its scenario-file spelling, or nullopt.
std::optional<PredicateKind> DirectionalKind(const std::string& name) {
  if (name == "left_of") return PredicateKind::kLeftOf;
  if (name == "right_of") return PredicateKind::kRightOf;
  if (name == "in_front_of") return PredicateKind::kInFrontOf;
  if (name == "behind") return PredicateKind::kBehind;
  return std::nullopt;
}

bool IsDirectional(PredicateKind kind) {
  return kind == PredicateKind::kLeftOf || kind == PredicateKind::kRightOf || kind == PredicateKind::kInFrontOf ||
         kind == PredicateKind::kBehind;
}

Preferences ParsePreferences(const Reader& r, const YAML::Node& node) {
  Preferences out;
  r.CheckKeys(node, "preferences", {"beside", "next_to", "in_front_of", "next_to_distance", "against_convention"});
  auto direction = [&](const char* key, PredicateKind& into) {
    if (const YAML::Node value = node[key]) {
      const std::string text = r.String(value, std::string("preferences.") + key);
      const auto kind = DirectionalKind(text);
      if (!kind) r.Fail(value, std::string("unknown meaning '") + text + "' of preferences." + key, "one of left_of, right_of, in_front_of, behind");
      into = *kind;
    }
  };
  direction("beside", out.beside);
  direction("next_to", out.next_to);
  direction("in_front_of", out.in_front_of);
  if (const YAML::Node flag = node["against_convention"]) {
    const std::string text = r.String(flag, "preferences.against_convention");
    if (text != "true" && text != "false") r.Fail(flag, "preferences.against_convention is '" + text + "'", "true or false");
    out.against_convention = text == "true";
  }
  if (out.in_front_of != PredicateKind::kInFrontOf && !out.against_convention) {
    r.Fail(node["in_front_of"], "preferences.in_front_of reads \"in front of\" against the system prompt's convention "
           "(farther from the arms)", "in_front_of: in_front_of, or against_convention: true to mark the family");
  }
  if (const YAML::Node d = node["next_to_distance"]) {
    out.next_to_distance = r.Number(d, "preferences.next_to_distance");
    if (out.next_to_distance < 0.05 || out.next_to_distance > 0.20) {
      r.Fail(d, "preferences.next_to_distance is " + d.Scalar() + " m", "a centre-to-centre distance in [0.05, 0.20] m (cubes are 5 cm)");
    }
  }
  return out;
}

// Fails at the predicate's line and column in the file.
[[noreturn]] void FailAt(const Reader& r, const Predicate& p, const std::string& what, const std::string& expected) {
  throw InputError(r.path().string() + ":" + std::to_string(p.line) + ":" + std::to_string(std::max(p.column, 1)) +
                   ": " + what + "; expected " + expected);
}

// One "a rests on b" fact of a goal (on_top, or a pair of a stack), with the predicate it came from.
struct Support {
  std::string upper, lower;
  const Predicate* from;
};

// Rejects goals that no final state can satisfy: an object on two supports, two objects on one,
// a support cycle, an object both on another and on the table, opposite directions to the same
// reference, disjoint distance ranges, an on_top with a directional offset beyond its tolerance,
// two distant `at` targets. `list` names the list for messages ("goal", "steps[1]").
void CheckConsistent(const Reader& r, const std::vector<Predicate>& goal, const std::string& list) {
  std::vector<Support> supports;
  for (const Predicate& p : goal) {
    if (p.kind == PredicateKind::kOnTop) supports.push_back({p.objects[0], p.reference, &p});
    if (p.kind == PredicateKind::kStacked) {
      for (std::size_t i = 1; i < p.objects.size(); ++i) supports.push_back({p.objects[i], p.objects[i - 1], &p});
    }
  }
  for (std::size_t i = 0; i < supports.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const Support& a = supports[j];
      const Support& b = supports[i];
      if (a.upper == b.upper && a.lower != b.lower) {
        FailAt(r, *b.from, list + " puts " + Display(b.upper) + " on top of both " + Display(a.lower) + " (line " +
                               std::to_string(a.from->line) + ") and " + Display(b.lower),
               "one support per object");
      }
      if (a.lower == b.lower && a.upper != b.upper) {
        FailAt(r, *b.from, list + " puts both " + Display(a.upper) + " (line " + std::to_string(a.from->line) + ") and " +
                               Display(b.upper) + " on top of " + Display(b.lower),
               "at most one object on top of another (a 5 cm top face holds one cube)");
      }
    }
  }
  // Cycles: follow upper -> lower; a chain longer than the number of supports loops.
  for (const Support& start : supports) {
    std::string at = start.lower;
    for (std::size_t hops = 0; hops <= supports.size(); ++hops) {
      const auto next = std::find_if(supports.begin(), supports.end(), [&](const Support& s) { return s.upper == at; });
      if (next == supports.end()) break;
      if (next->lower == start.upper) {
        FailAt(r, *start.from, list + " makes a support cycle: " + Display(start.upper) + " rests on " + Display(start.lower) +
                                   ", which ends up resting on " + Display(start.upper),
               "supports that end on the table");
      }
      at = next->lower;
    }
  }
  for (const Predicate& p : goal) {
    if (p.kind != PredicateKind::kOnTable) continue;
    for (const Support& s : supports) {
      if (s.upper == p.objects[0]) {
        FailAt(r, p, list + " wants " + Display(s.upper) + " on the table and on top of " + Display(s.lower) + " (line " +
                         std::to_string(s.from->line) + ")",
               "an object either on the table or on another");
      }
    }
  }
  for (std::size_t i = 0; i < goal.size(); ++i) {
    const Predicate& b = goal[i];
    if (IsDirectional(b.kind)) {
      for (const Support& s : supports) {
        if (s.upper == b.objects[0] && s.lower == b.reference && b.min > s.from->tolerance) {
          FailAt(r, b, list + " wants " + Display(s.upper) + " on top of " + Display(s.lower) + " and at least " + Cm(b.min) +
                           " cm " + PredicateKindName(b.kind) + " it (on_top tolerance " + Cm(s.from->tolerance) + " cm)",
                 "a directional min within the on_top tolerance, or no on_top");
        }
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const Predicate& a = goal[j];
      if (IsDirectional(a.kind) && IsDirectional(b.kind)) {
        const bool same_pair = a.objects[0] == b.objects[0] && a.reference == b.reference;
        const bool swapped = a.objects[0] == b.reference && a.reference == b.objects[0];
        if (a.frame != b.frame) continue;
        if ((same_pair && b.kind == Opposite(a.kind)) || (swapped && b.kind == a.kind)) {
          FailAt(r, b, list + " wants " + Display(b.objects[0]) + " " + PredicateKindName(b.kind) + " " + Display(b.reference) +
                           " but line " + std::to_string(a.line) + " wants " + Display(a.objects[0]) + " " +
                           PredicateKindName(a.kind) + " " + Display(a.reference),
                 "directions that do not contradict each other");
        }
        if (same_pair && b.kind == a.kind && (b.min > a.max || a.min > b.max)) {
          FailAt(r, b, list + " gives " + Display(b.objects[0]) + " " + PredicateKindName(b.kind) + " " + Display(b.reference) +
                           " the range " + Cm(b.min) + "-" + Cm(b.max) + " cm, disjoint from line " + std::to_string(a.line),
                 "overlapping distance ranges");
        }
      }
      if (a.kind == PredicateKind::kAt && b.kind == PredicateKind::kAt && a.objects[0] == b.objects[0] &&
          (a.position - b.position).norm() > a.tolerance + b.tolerance) {
        FailAt(r, b, list + " wants " + Display(b.objects[0]) + " at two points " + Cm((a.position - b.position).norm()) +
                         " cm apart (lines " + std::to_string(a.line) + " and " + std::to_string(b.line) + ")",
               "one target per object");
      }
    }
  }
}

// Rejects a goal that needs an object somewhere no arm reaches: an `at` target, or the nominal
// target of a directional predicate (the reference's default position plus the preferred
// distance, clamped into [min, max], along the direction) whose reference the goal never moves.
void CheckReachable(const Reader& r, const std::vector<Predicate>& goal, const std::vector<Predicate>& all_moves,
                    const std::vector<Placement>& layout, const Preferences& prefs, const std::string& list) {
  auto moved = [&](const std::string& name) {
    return std::any_of(all_moves.begin(), all_moves.end(), [&](const Predicate& p) {
      if (p.kind == PredicateKind::kStacked) return std::find(p.objects.begin() + 1, p.objects.end(), name) != p.objects.end();
      return p.kind != PredicateKind::kUpright && p.kind != PredicateKind::kOnTable && p.objects[0] == name;
    });
  };
  for (const Predicate& p : goal) {
    std::optional<Vec3> target;
    if (p.kind == PredicateKind::kAt) target = p.position;
    if (IsDirectional(p.kind) && p.frame == Frame::kWorld && !moved(p.reference)) {
      const auto ref = std::find_if(layout.begin(), layout.end(), [&](const Placement& pl) { return pl.object == p.reference; });
      if (ref != layout.end()) {
        const double d = std::clamp(prefs.next_to_distance, p.min, p.max);
        target = ref->position + d * WorldDirection(p.kind);
      }
    }
    if (target && !ReachingArm(target->x(), target->y())) {
      FailAt(r, p, list + " needs " + Display(p.objects[0]) + " at (" + Cm(target->x()) + ", " + Cm(target->y()) +
                       ") cm, which no arm reaches",
             "a target inside an arm's reach: x in [35, 80] cm and |y| in [20, 60] cm");
    }
  }
}

// Checks that every colour word and object noun of an instruction names an object on the table.
void CheckInstruction(const Reader& r, const YAML::Node& node, const std::string& text, const std::vector<Placement>& layout,
                      const sim::SceneModel& scene, const std::string& context) {
  static const std::vector<std::string> kColours = {"red", "blue", "green", "purple", "yellow", "orange", "black",
                                                    "white", "pink", "brown", "grey", "gray", "cyan", "magenta", "violet"};
  // Object nouns and the display-name word they refer to ("" for things this world never has).
  static const std::vector<std::pair<std::string, std::string>> kNouns = {
      {"cube", "cube"}, {"cubes", "cube"}, {"block", "cube"}, {"blocks", "cube"}, {"box", "cube"}, {"boxes", "cube"},
      {"can", "can"}, {"cans", "can"}, {"beer", "can"}, {"gear", "gear"}, {"gears", "gear"}, {"cog", "gear"},
      {"bottle", ""}, {"cup", ""}, {"mug", ""}, {"bowl", ""}, {"ball", ""}, {"sphere", ""}, {"plate", ""},
      {"cylinder", ""}, {"pen", ""}, {"spoon", ""}, {"apple", ""}, {"banana", ""}, {"tray", ""}, {"basket", ""},
      {"pyramid", ""}, {"cone", ""}, {"bolt", ""}, {"screw", ""}};
  std::vector<std::string> present;  // display-name words of the objects on the table
  std::vector<std::string> names;
  for (const Placement& p : layout) {
    const auto index = scene.FindObject(p.object);
    if (!index) continue;
    const std::string& display = scene.objects()[*index].display_name;
    names.push_back(display);
    for (const std::string& w : Words(display)) present.push_back(w);
  }
  auto has = [&](const std::string& w) { return std::find(present.begin(), present.end(), w) != present.end(); };
  for (const std::string& w : Words(text)) {
    const bool colour = std::find(kColours.begin(), kColours.end(), w) != kColours.end();
    const auto noun = std::find_if(kNouns.begin(), kNouns.end(), [&](const auto& n) { return n.first == w; });
    const bool unknown = (colour && !has(w)) || (noun != kNouns.end() && (noun->second.empty() || !has(noun->second)));
    if (unknown) {
      r.Fail(node, context + " mentions '" + w + "', which names no object on the table (\"" + text + "\")",
             "an instruction about the objects on the table: " + Join(names));
    }
  }
}

// Uniform double in [lo, hi) from 53 bits of the generator (portable, unlike the distributions).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

const char* CategoryName(Category category) { return NameOf(kCategoryNames, category); }

std::optional<Category> ParseCategory(const std::string& name) { return ValueOf(kCategoryNames, name); }

std::optional<PredicateKind> Preferences::Meaning(const std::string& word) const {
  if (word == "beside") return beside;
  if (word == "next to" || word == "next_to") return next_to;
  if (word == "in front of" || word == "in_front_of") return in_front_of;
  if (word == "behind") return Opposite(in_front_of);
  return std::nullopt;
}

std::string Preferences::Describe() const {
  std::ostringstream out;
  out << "beside=" << PredicateKindName(beside) << " next_to=" << PredicateKindName(next_to) << "@" << std::fixed
      << std::setprecision(2) << next_to_distance << " in_front_of=" << PredicateKindName(in_front_of);
  return out.str();
}

Vec3 WorldDirection(PredicateKind kind) {
  switch (kind) {
    case PredicateKind::kLeftOf: return Vec3(0, 1, 0);
    case PredicateKind::kRightOf: return Vec3(0, -1, 0);
    case PredicateKind::kInFrontOf: return Vec3(1, 0, 0);
    case PredicateKind::kBehind: return Vec3(-1, 0, 0);
    default: return Vec3::Zero();
  }
}

PredicateKind Opposite(PredicateKind kind) {
  switch (kind) {
    case PredicateKind::kLeftOf: return PredicateKind::kRightOf;
    case PredicateKind::kRightOf: return PredicateKind::kLeftOf;
    case PredicateKind::kInFrontOf: return PredicateKind::kBehind;
    case PredicateKind::kBehind: return PredicateKind::kInFrontOf;
    default: return kind;
  }
}

const std::vector<Zone>& ReachZones() {
  static const std::vector<Zone> kZones = {{"right", 0.35, 0.80, -0.60, -0.20}, {"left", 0.35, 0.80, 0.20, 0.60}};
  return kZones;
}

std::optional<sim::ArmSide> ReachingArm(double x, double y) {
  const auto& zones = ReachZones();
  if (zones[0].Contains(x, y)) return sim::ArmSide::kRight;
  if (zones[1].Contains(x, y)) return sim::ArmSide::kLeft;
  return std::nullopt;
}

bool Zone::Contains(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }

const char* PredicateKindName(PredicateKind kind) { return NameOf(kPredicateKindNames, kind); }

const char* FrameName(Frame frame) { return NameOf(kFrameNames, frame); }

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
      out << subject << " upright (tolerance " << std::fixed << std::setprecision(1) << Degrees(tolerance) << " deg)";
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
  r.CheckKeys(root, "the scenario", {"name", "description", "scene", "goal", "perturbations", "step_cap", "category",
                                      "family", "instructions", "preferences", "steps"});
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
      if (!objects.IsMap()) r.Fail(objects, "scene.objects is " + ShownYaml(objects), "a map of object name -> {position: [x, y], yaw: rad}");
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
        if (const double rest = RestingZ(scene, index); p.position.z() < rest - kPlacementSlackZ || p.position.z() > rest + kMaxStartHeight) {
          r.Fail(pos, context + ".position z = " + Cm(p.position.z()) + " cm is " + (p.position.z() < rest ? "below" : "far above") +
                          " the table (the object rests at z = " + Cm(rest) + " cm)",
                 "z from " + Cm(rest - kPlacementSlackZ) + " to " + Cm(rest + kMaxStartHeight) + " cm, or [x, y] alone");
        }
        if (value["yaw"]) p.yaw = r.Number(value["yaw"], context + ".yaw");
        // Two objects may not start inside one another.
        for (const Placement& other : s.layout) {
          const sim::ObjectInfo& a = scene.objects()[static_cast<std::size_t>(index)];
          const sim::ObjectInfo& b = scene.objects()[static_cast<std::size_t>(*scene.FindObject(other.object))];
          const double horizontal = std::hypot(p.position.x() - other.position.x(), p.position.y() - other.position.y());
          const double vertical = std::abs(p.position.z() - other.position.z());
          if (horizontal < 0.5 * (a.extents.head<2>().minCoeff() + b.extents.head<2>().minCoeff()) &&
              vertical < 0.5 * (a.extents.z() + b.extents.z())) {
            r.Fail(pos, context + ".position puts " + Display(name) + " inside " + Display(other.object) + " (centres " + Cm(horizontal) +
                            " cm apart)",
                   "objects apart by at least their half sizes");
          }
        }
        s.layout.push_back(p);
      }
    }
    if (const YAML::Node rnd = sc["randomize"]) s.randomize = ParseRandomization(r, rnd, scene);
  }

  const YAML::Node goal = r.Required(root, "goal", "the scenario", "goal: a list of predicates");
  if (!goal.IsSequence() || goal.size() == 0) r.Fail(goal, "goal is " + ShownYaml(goal), "a non-empty list of predicates");
  if (goal.size() > kMaxGoalPredicates) {
    r.Fail(goal, "goal lists " + std::to_string(goal.size()) + " predicates", "at most " + std::to_string(kMaxGoalPredicates) + " (docs/limits.md)");
  }
  for (std::size_t i = 0; i < goal.size(); ++i) s.goal.push_back(ParsePredicate(r, goal[i], static_cast<int>(i), scene));

  if (const YAML::Node perts = root["perturbations"]; perts && !perts.IsNull()) {
    if (!perts.IsSequence()) r.Fail(perts, "perturbations is " + ShownYaml(perts), "a list of perturbations");
    for (std::size_t i = 0; i < perts.size(); ++i) {
      s.perturbations.push_back(ParsePerturbation(r, perts[i], static_cast<int>(i), scene));
    }
  }
  if (root["step_cap"]) s.step_cap = static_cast<int>(r.Integer(root["step_cap"], "step_cap", 1, 1000));

  // Table 1 fields.
  if (const YAML::Node cat = root["category"]) {
    const std::string text = r.String(cat, "category");
    s.category = ParseCategory(text);
    if (!s.category) r.Fail(cat, "unknown category '" + text + "'", "one of single_arm, cross_arm, long_horizon");
  }
  s.family = root["family"] ? r.String(root["family"], "family") : s.name;
  if (s.family.empty()) r.Fail(root["family"], "family is empty", "a non-empty family name");
  if (const YAML::Node prefs = root["preferences"]) s.preferences = ParsePreferences(r, prefs);
  const std::vector<Placement> layout = DefaultLayout(s, scene);
  if (const YAML::Node list = root["instructions"]) {
    if (!list.IsSequence() || list.size() != 5) {
      r.Fail(list, "instructions is " + (list.IsSequence() ? "a list of " + std::to_string(list.size()) + " variants" : ShownYaml(list)),
             "a list of exactly 5 linguistic variants of the instruction");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string context = "instructions[" + std::to_string(i) + "]";
      const std::string text = r.String(list[i], context);
      if (text.find_first_not_of(" \t") == std::string::npos) r.Fail(list[i], context + " is empty", "an instruction sentence");
      for (std::size_t j = 0; j < s.instructions.size(); ++j) {
        if (s.instructions[j] == text) {
          r.Fail(list[i], context + " repeats instructions[" + std::to_string(j) + "]", "five different variants");
        }
      }
      CheckInstruction(r, list[i], text, layout, scene, context);
      s.instructions.push_back(text);
      s.instruction_lines.push_back(list[i].Mark().line + 1);
    }
  } else if (s.category) {
    r.Fail(root, "a Table 1 scenario (category " + std::string(CategoryName(*s.category)) + ") has no instructions",
           "instructions: a list of exactly 5 linguistic variants");
  }
  std::vector<Predicate> all_moves = s.goal;
  if (const YAML::Node steps = root["steps"]; steps && !steps.IsNull()) {
    if (!steps.IsSequence() || steps.size() < 2) {
      r.Fail(steps, "steps is " + ShownYaml(steps) + (steps.IsSequence() ? " of " + std::to_string(steps.size()) : ""),
             "a list of at least two predicates, one per step, in order");
    }
    if (steps.size() > kMaxGoalPredicates) {
      r.Fail(steps, "steps lists " + std::to_string(steps.size()) + " steps", "at most " + std::to_string(kMaxGoalPredicates) + " (docs/limits.md)");
    }
    for (std::size_t i = 0; i < steps.size(); ++i) {
      Step step;
      step.predicates.push_back(ParsePredicate(r, steps[i], static_cast<int>(i), scene, "steps"));
      step.line = step.predicates.back().line;
      all_moves.push_back(step.predicates.back());
      s.steps.push_back(std::move(step));
    }
  }
  if (s.category == Category::kLongHorizon && s.steps.size() < 2) {
    r.Fail(root, "a long_horizon scenario has " + std::to_string(s.steps.size()) + " steps",
           "steps: at least two predicates, one per step of the instruction");
  }
  CheckConsistent(r, s.goal, "goal");
  CheckReachable(r, s.goal, all_moves, layout, s.preferences, "goal");
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    CheckReachable(r, s.steps[i].predicates, all_moves, layout, s.preferences, "steps[" + std::to_string(i) + "]");
  }
  if (s.randomize && s.randomize->draw == LayoutDraw::kZones) {  // every family can be drawn
    for (std::uint64_t seed = 0; seed < kLoadCheckDraws; ++seed) {
      try {
        SampleLayout(s, scene, seed);
      } catch (const InputError& e) {
        r.Fail(root["scene"]["randomize"], "the layout cannot be drawn (seed " + std::to_string(seed) + "): " + e.what(),
               "zones, side constraints and a min_separation that leave every step in reach");
      }
    }
  }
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

std::filesystem::path FindScenario(const std::string& path_or_name) {
  if (std::filesystem::exists(path_or_name)) return path_or_name;
  const std::filesystem::path named = ScenarioPath(path_or_name);
  if (std::filesystem::exists(named)) return named;
  throw InputError("scenario '" + path_or_name + "' not found (neither a file nor " + named.string() + ")");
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

std::vector<Placement> DefaultLayout(const Scenario& scenario, const sim::SceneModel& scene) {
  // Listed objects, then unlisted ones whose keyframe placement is on the table.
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
  return layout;
}

namespace {

// The zone of each listed position (null: the object stays where it is listed).
std::vector<const Zone*> ZonesOf(const std::vector<Placement>& layout, const Randomization& rnd) {
  std::vector<const Zone*> zone_of(layout.size(), nullptr);
  for (std::size_t i = 0; i < layout.size(); ++i) {
    for (const Zone& zone : rnd.zones) {
      if (zone.Contains(layout[i].position.x(), layout[i].position.y())) {
        zone_of[i] = &zone;
        break;
      }
    }
  }
  return zone_of;
}

// True when (x, y) keeps `separation` (m) from every placed object of `out` but `skip`.
bool Clear(const std::vector<Placement>& out, const std::vector<bool>& placed, std::size_t skip, double x, double y,
           double separation) {
  for (std::size_t j = 0; j < out.size(); ++j) {
    if (j == skip || !placed[j]) continue;
    const double dx = out[j].position.x() - x, dy = out[j].position.y() - y;
    if (dx * dx + dy * dy < separation * separation) return false;
  }
  return true;
}

// The far edge of the table where a drawn distractor stands (world, m): in view, out of the way.
constexpr double kDistractorX[2] = {0.84, 0.94};
constexpr double kDistractorY[2] = {-0.12, 0.12};
// How far a placement target keeps from the objects that stay (centre to centre, m).
constexpr double kTargetClearance = 0.06;
// The most drawn objects one zone takes.
constexpr std::size_t kZoneCapacity = 3;
// Draws of a zones layout before giving up.
constexpr int kZoneRounds = 400;

std::vector<Placement> SampleJitter(const Scenario& scenario, std::vector<Placement> layout, std::mt19937_64& rng) {
  const Randomization& rnd = *scenario.randomize;
  const std::vector<const Zone*> zone_of = ZonesOf(layout, rnd);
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

// Every split of the drawn objects between the zones that keeps the side constraints and puts at
// most kZoneCapacity in a zone; each entry gives the zone index of every drawn object.
std::vector<std::vector<std::size_t>> Splits(const std::vector<std::string>& drawn, const Randomization& rnd) {
  std::vector<std::vector<std::size_t>> out;
  const std::size_t zones = rnd.zones.size(), n = drawn.size();
  if (zones == 0 || n > 10) return out;
  std::vector<std::size_t> assign(n, 0);
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(drawn.begin(), drawn.end(), name) - drawn.begin());
  };
  for (std::size_t code = 0, total = static_cast<std::size_t>(std::pow(zones, n)); code < total; ++code) {
    std::size_t c = code;
    std::vector<std::size_t> count(zones, 0);
    for (std::size_t i = 0; i < n; ++i, c /= zones) ++count[assign[i] = c % zones];
    if (*std::max_element(count.begin(), count.end()) > kZoneCapacity) continue;
    bool ok = true;
    for (const SideConstraint& side : rnd.sides) {
      const std::size_t a = index(side.a), b = index(side.b);
      if (a >= n || b >= n) continue;  // a constraint on an object that is not drawn
      ok = ok && ((assign[a] == assign[b]) == side.same);
    }
    if (ok) out.push_back(assign);
  }
  return out;
}

std::vector<Placement> SampleZones(const Scenario& scenario, const sim::SceneModel& scene, const std::vector<Placement>& layout,
                                   std::mt19937_64& rng) {
  const Randomization& rnd = *scenario.randomize;
  const std::vector<const Zone*> zone_of = ZonesOf(layout, rnd);
  std::vector<std::string> drawn;
  for (std::size_t i = 0; i < layout.size(); ++i) {
    if (zone_of[i]) drawn.push_back(layout[i].object);
  }
  const auto splits = Splits(drawn, rnd);
  if (splits.empty()) {
    throw InputError(scenario.path.string() + ": no split of " + Join(drawn) + " between the zones keeps the side constraints "
                     "with at most " + std::to_string(kZoneCapacity) + " objects in a zone; expected consistent same_side and "
                     "opposite_sides pairs");
  }
  // Distractors: objects the scenario does not place (they rest under the table).
  std::vector<std::string> spare;
  for (const auto& object : scene.objects()) {
    if (std::none_of(layout.begin(), layout.end(), [&](const Placement& p) { return p.object == object.name; })) {
      spare.push_back(object.name);
    }
  }
  std::string last_problem = "no draw";
  for (int round = 0; round < kZoneRounds; ++round) {
    const std::vector<std::size_t>& split = splits[static_cast<std::size_t>(rng() % splits.size())];
    std::vector<Placement> out = layout;
    std::vector<bool> placed(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) placed[i] = zone_of[i] == nullptr;
    bool ok = true;
    for (std::size_t i = 0, k = 0; i < out.size() && ok; ++i) {
      if (!zone_of[i]) continue;
      const Zone& zone = rnd.zones[split[k++]];
      ok = false;
      for (int attempt = 0; attempt < rnd.max_tries && !ok; ++attempt) {
        const double x = Uniform(rng, zone.x_min, zone.x_max), y = Uniform(rng, zone.y_min, zone.y_max);
        if (!Clear(out, placed, i, x, y, rnd.min_separation)) continue;
        out[i].position = Vec3(x, y, RestingZ(scene, *scene.FindObject(out[i].object)));
        placed[i] = ok = true;
      }
    }
    if (!ok) {
      last_problem = "the objects do not fit their zones " + Cm(rnd.min_separation) + " cm apart";
      continue;
    }
    if (!spare.empty() && Uniform(rng, 0.0, 1.0) < rnd.distractors) {
      const std::string& name = spare[static_cast<std::size_t>(rng() % spare.size())];
      const double x = Uniform(rng, kDistractorX[0], kDistractorX[1]), y = Uniform(rng, kDistractorY[0], kDistractorY[1]);
      const double yaw = Uniform(rng, -kPi, kPi);
      placed.push_back(true);
      if (Clear(out, placed, out.size(), x, y, rnd.min_separation)) {
        out.push_back({name, Vec3(x, y, RestingZ(scene, *scene.FindObject(name))), yaw});
      }
    }
    const auto problem = LayoutProblem(scenario, scene, out);
    if (!problem) return out;
    last_problem = *problem;
  }
  throw InputError(scenario.path.string() + ": no zones draw of " + std::to_string(kZoneRounds) +
                   " met the scenario's steps (last: " + last_problem + "); expected side constraints and zones "
                   "that leave every target in reach");
}

}  // namespace

std::vector<Placement> SampleLayout(const Scenario& scenario, const sim::SceneModel& scene, std::uint64_t seed) {
  std::vector<Placement> layout = DefaultLayout(scenario, scene);
  if (!scenario.randomize) return layout;
  std::mt19937_64 rng(SeedFor(HashCombine(seed, scenario.randomize->seed_offset), "scenario/layout/" + scenario.name));
  if (scenario.randomize->draw == LayoutDraw::kZones) return SampleZones(scenario, scene, layout, rng);
  return SampleJitter(scenario, std::move(layout), rng);
}

std::optional<std::string> LayoutProblem(const Scenario& scenario, const sim::SceneModel& scene,
                                         const std::vector<Placement>& layout) {
  std::map<std::string, Vec3> at;
  for (const Placement& p : layout) at[p.object] = p.position;
  const double separation = scenario.randomize ? scenario.randomize->min_separation : 0.05;
  for (std::size_t i = 0; i < layout.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const double d = (layout[i].position - layout[j].position).head<2>().norm();
      if (d < separation - 1e-9) {
        return Display(layout[i].object) + " and " + Display(layout[j].object) + " are " + Cm(d) + " cm apart, less than " +
               Cm(separation) + " cm";
      }
    }
  }
  if (scenario.randomize) {
    const std::vector<Placement> listed = DefaultLayout(scenario, scene);
    const std::vector<const Zone*> zone_of = ZonesOf(listed, *scenario.randomize);
    for (std::size_t i = 0; i < listed.size(); ++i) {
      if (!zone_of[i]) continue;
      const Vec3& p = at[listed[i].object];
      const bool inside = std::any_of(scenario.randomize->zones.begin(), scenario.randomize->zones.end(),
                                      [&](const Zone& z) { return z.Contains(p.x(), p.y()); });
      if (!inside) return Display(listed[i].object) + " at (" + Cm(p.x()) + ", " + Cm(p.y()) + ") cm is outside every zone";
    }
  }
  // Follow the steps (else the goal) in order from this layout; the first must still be to do.
  const std::vector<Predicate> relations = RequiredRelations(scenario);
  if (!relations.empty() && IsDirectional(relations[0].kind) && relations[0].frame == Frame::kWorld &&
      at.count(relations[0].objects[0]) && at.count(relations[0].reference)) {
    const Predicate& p = relations[0];
    const Vec3 u = WorldDirection(p.kind), d = at[p.objects[0]] - at[p.reference];
    const double along = d.head<2>().dot(u.head<2>()), across = std::abs(d.x() * u.y() - d.y() * u.x());
    if (along >= p.min && along <= p.max && across <= p.lateral_tolerance) {
      return Display(p.objects[0]) + " " + PredicateKindName(p.kind) + " " + Display(p.reference) + " holds at the start";
    }
  }
  for (const Predicate& p : relations) {
    const std::string& object = p.objects[0];
    if (!at.count(object) || !at.count(p.reference)) continue;
    Vec3 target = at[p.reference] + Vec3(0, 0, 0.05);
    if (p.kind != PredicateKind::kOnTop) {
      target = at[p.reference];
      if (p.frame != Frame::kCamera) target += std::clamp(scenario.preferences.next_to_distance, p.min, p.max) * WorldDirection(p.kind);
    }
    const auto from = ReachingArm(at[object].x(), at[object].y());
    const auto to = ReachingArm(target.x(), target.y());
    const std::string move = Display(object) + " " + PredicateKindName(p.kind) + " " + Display(p.reference);
    if (!from || !to) {
      return move + ": " + (!from ? Display(object) : "its target (" + Cm(target.x()) + ", " + Cm(target.y()) + ") cm") +
             " is out of every arm's reach";
    }
    if (scenario.category == Category::kSingleArm && *from != *to) return move + " needs two arms in a single_arm family";
    if (scenario.category == Category::kCrossArm && *from == *to) return move + " needs one arm only in a cross_arm family";
    for (const auto& [name, position] : at) {  // a place on the table must be free (a stack's top is)
      if (name == object || name == p.reference || p.kind == PredicateKind::kOnTop) continue;
      const double d = (position - target).head<2>().norm();
      if (d < kTargetClearance) return move + ": the target is " + Cm(d) + " cm from " + Display(name);
    }
    at[object] = target;
  }
  return std::nullopt;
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
