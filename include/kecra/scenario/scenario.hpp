// Scenario files (scenarios/*.yaml): the scene to load, the initial layout and its seeded
// randomisation, the goal predicates, perturbations and the step cap. The schema is in
// docs/scenarios.md. Loading is strict: every mistake is an InputError "FILE:LINE:COLUMN: ...".
// World frame: x forward (away from the arms), y left, z up; metres, radians, seconds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/core/enum_names.hpp"
#include "kecra/core/geometry.hpp"
#include "kecra/sim/scene.hpp"
#include "kecra/vocab/relation.hpp"

namespace kecra::scenario {

// Where one object starts: world-frame position of its body (centre), m, and yaw about world z,
// rad; the object is upright.
struct Placement {
  std::string object;  // MJCF body name, e.g. "red_cube"
  Vec3 position = Vec3::Zero();
  double yaw = 0.0;
};

// An axis-aligned rectangle of the table top in the world frame, m.
struct Zone {
  std::string name;  // e.g. "right"
  double x_min = 0.0, x_max = 0.0;
  double y_min = 0.0, y_max = 0.0;
  // Whether the world-frame point (x, y), m, lies inside (borders included).
  bool Contains(double x, double y) const;
};

// How a layout is drawn.
enum class LayoutDraw {
  kJitter,  // each object moves by up to `jitter` around its listed position, within its zone
  kZones,   // each object's side is drawn (two per zone, under the side constraints) and its
            // position anywhere in that zone; the draw is rejected unless every step is reachable
};
inline constexpr EnumName<LayoutDraw> kLayoutDrawNames[] = {{LayoutDraw::kJitter, "jitter"}, {LayoutDraw::kZones, "zones"}};
static_assert(IsCompleteTable(kLayoutDrawNames));

// Two objects that a zones draw puts on the same side (same zone) or on opposite sides.
struct SideConstraint {
  std::string a, b;  // MJCF body names
  bool same = true;
  int line = 0;      // 1-based line in the scenario file
};

// Seeded randomisation of the layout. Objects whose listed position lies in a zone are drawn;
// the others stay where they are. Every drawn object keeps at least min_separation (horizontal,
// centre to centre) from every other object on the table.
//  - jitter: each moves by a uniform offset in [-jitter, jitter] in x and y, within its zone.
//  - zones: the objects are split between the zones (the side constraints hold, at most three in
//    a zone), each at a uniform position in its zone; a draw is kept only when every step's (else
//    the goal's) target, followed in order, lies in an arm's reach, with one arm for object and
//    target in a single_arm family and the other arm's side in a cross_arm one, and 6 cm clear of
//    the objects that stay. With probability `distractors`, the beer can or the gear (whichever
//    the scenario does not place) is put in view at the far edge of the table.
struct Randomization {
  std::uint64_t seed_offset = 0;  // mixed into the trial seed
  LayoutDraw draw = LayoutDraw::kJitter;
  double jitter = 0.03;           // m (jitter draws)
  double min_separation = 0.08;   // m
  std::vector<Zone> zones;        // default: right {x 0.40..0.75, y -0.55..-0.25}, left mirrored
  int max_tries = 1000;           // rejection-sampling attempts per object
  std::vector<SideConstraint> sides;  // zones draws
  double distractors = 0.0;       // zones draws: probability of a distractor in view, [0, 1]
};

// The kinds of goal predicate (closed set): the six relations of a plan (vocab::Relation, same
// order and spelling) and three more.
enum class PredicateKind { kOnTop, kLeftOf, kRightOf, kInFrontOf, kBehind, kAt, kStacked, kUpright, kOnTable };
inline constexpr EnumName<PredicateKind> kPredicateKindNames[] = {
    {PredicateKind::kOnTop, "on_top"},     {PredicateKind::kLeftOf, "left_of"}, {PredicateKind::kRightOf, "right_of"},
    {PredicateKind::kInFrontOf, "in_front_of"}, {PredicateKind::kBehind, "behind"}, {PredicateKind::kAt, "at"},
    {PredicateKind::kStacked, "stacked"}, {PredicateKind::kUpright, "upright"}, {PredicateKind::kOnTable, "on_table"}};
static_assert(IsCompleteTable(kPredicateKindNames));
// Scenario-file spelling of a kind, e.g. "on_top".
const char* PredicateKindName(PredicateKind kind);

// The predicate kind of a plan's relation.
constexpr PredicateKind KindOf(vocab::Relation relation) { return static_cast<PredicateKind>(relation); }
// The plan relation a kind is, or nullopt for stacked, upright and on_table.
constexpr std::optional<vocab::Relation> RelationOf(PredicateKind kind) {
  if (static_cast<int>(kind) > static_cast<int>(PredicateKind::kAt)) return std::nullopt;
  return static_cast<vocab::Relation>(kind);
}
static_assert(std::string_view(NameOf(kPredicateKindNames, KindOf(vocab::Relation::kBehind))) ==
                  vocab::RelationName(vocab::Relation::kBehind) &&
              std::string_view(NameOf(kPredicateKindNames, KindOf(vocab::Relation::kAt))) == vocab::RelationName(vocab::Relation::kAt),
              "the first six predicate kinds are the plan's relations, in order");

// The frame in which a directional predicate (left_of, right_of, in_front_of, behind) is judged.
enum class Frame { kWorld, kLeftArm, kRightArm, kCamera };
inline constexpr EnumName<Frame> kFrameNames[] = {
    {Frame::kWorld, "world"}, {Frame::kLeftArm, "left_arm"}, {Frame::kRightArm, "right_arm"}, {Frame::kCamera, "camera"}};
static_assert(IsCompleteTable(kFrameNames));
// Scenario-file spelling of a frame, e.g. "left_arm".
const char* FrameName(Frame frame);

// One goal predicate, with names resolved to MJCF body names and defaults filled in.
struct Predicate {
  PredicateKind kind = PredicateKind::kOnTop;
  // The subject(s): one object, or for kStacked all of them, bottom first.
  std::vector<std::string> objects;
  std::string reference;  // the reference object of on_top and the directional kinds, else empty
  // on_top / stacked: horizontal tolerance, m; at: distance tolerance, m; upright: tilt
  // tolerance, rad; on_table: vertical tolerance of the bottom against the table top, m.
  double tolerance = 0.0;
  double vertical_tolerance = 0.0;  // on_top / stacked: |bottom − reference top|, m
  double min = 0.0;                 // directional: distance along the direction, m
  double max = std::numeric_limits<double>::infinity();
  double lateral_tolerance = 0.05;  // directional: |offset across the direction|, m
  Vec3 position = Vec3::Zero();     // at: world-frame target of the object's centre, m
  Frame frame = Frame::kWorld;      // directional kinds only
  int line = 0;                     // 1-based line in the scenario file
  int column = 0;                   // 1-based column of the predicate's key
  // Human-readable statement, e.g. "red cube on top of blue cube (tolerance 1.5 cm)".
  std::string Describe() const;
};

// The kinds of perturbation (closed set).
enum class PerturbationKind { kSlip };
// How a slip happens: the gripper loosens to an opening, or the held object is displaced.
enum class SlipMode { kLoosen, kDisplace };
inline constexpr EnumName<SlipMode> kSlipModeNames[] = {{SlipMode::kLoosen, "loosen"}, {SlipMode::kDisplace, "displace"}};
static_assert(IsCompleteTable(kSlipModeNames));

// A perturbation the executor applies; exactly one of during_pose / at_time is set.
struct Perturbation {
  PerturbationKind kind = PerturbationKind::kSlip;
  std::string object;             // MJCF body name
  std::optional<int> during_pose; // 1-based index of the executed pose during which it fires
  std::optional<double> at_time;  // simulation time, s
  SlipMode mode = SlipMode::kLoosen;
  double opening = 0.6;           // loosen: gripper opening in [0, 1] (1 = fully open)
  double duration = 0.3;          // loosen: how long the gripper stays loosened, s
  Vec3 offset = Vec3::Zero();     // displace: world-frame displacement of the object, m
  int line = 0;                   // 1-based line in the scenario file
};

// The Table 1 task categories (section 4.1 of the paper).
enum class Category { kSingleArm, kCrossArm, kLongHorizon };
inline constexpr EnumName<Category> kCategoryNames[] = {
    {Category::kSingleArm, "single_arm"}, {Category::kCrossArm, "cross_arm"}, {Category::kLongHorizon, "long_horizon"}};
static_assert(IsCompleteTable(kCategoryNames));
// Scenario-file spelling of a category: "single_arm", "cross_arm" or "long_horizon".
const char* CategoryName(Category category);
// Parses a category spelling; nullopt if unknown.
std::optional<Category> ParseCategory(const std::string& name);

// The operator's hidden preferences: what the ambiguous spatial words of an instruction mean to
// this operator. The planner never sees them; the scripted operator and the goal use them. Each
// meaning is a directional kind (kLeftOf, kRightOf, kInFrontOf, kBehind) judged in the world frame
// as the operator sees the table from behind the arms (left +y, right -y, in front +x).
struct Preferences {
  PredicateKind beside = PredicateKind::kLeftOf;        // "beside"
  PredicateKind next_to = PredicateKind::kLeftOf;       // "next to", "by", "near"
  PredicateKind in_front_of = PredicateKind::kInFrontOf;  // "in front of"; "behind" is its opposite
  double next_to_distance = 0.09;  // how far "beside"/"next to" is, centre to centre, m
  // The family wants a word read against the system prompt's stated convention (in_front_of
  // meaning toward the arms); a one-shot plan that follows the prompt cannot meet it, and reports
  // count such families apart. Required (true) for such a reading.
  bool against_convention = false;
  // What an ambiguous word means, e.g. Meaning("beside") == kLeftOf; nullopt for a word that is
  // not one of beside, next to, in front of, behind.
  std::optional<PredicateKind> Meaning(const std::string& word) const;
  // Short form for records, e.g. "beside=left_of next_to=left_of@0.09 in_front_of=in_front_of".
  std::string Describe() const;
};

// One step of a multi-step instruction: the predicates that hold once the step is done (used to
// check that a plan does every step, in order; the episode is judged on `goal`).
struct Step {
  std::vector<Predicate> predicates;
  int line = 0;  // 1-based line of the step in the scenario file
};

// A loaded, validated scenario.
struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path path;        // the scenario file
  std::filesystem::path model_path;  // the MJCF file (absolute)
  int width = 640;                   // camera image size, px
  int height = 360;
  std::vector<Placement> layout;     // objects listed under scene.objects, in file order
  std::optional<Randomization> randomize;
  std::vector<Predicate> goal;
  std::vector<Perturbation> perturbations;
  int step_cap = 20;
  // Table 1 fields (all optional for a plain scenario; see docs/scenarios.md).
  std::optional<Category> category;
  std::string family;                     // the instruction family (default: name)
  std::vector<std::string> instructions;  // exactly five linguistic variants when present
  std::vector<int> instruction_lines;     // 1-based line of each variant
  Preferences preferences;                // the operator's hidden preferences
  std::vector<Step> steps;                // in order; empty for a one-step instruction
};

// A directional kind's world-frame unit direction (+y for kLeftOf, -y kRightOf, +x kInFrontOf,
// -x kBehind); zero for other kinds.
Vec3 WorldDirection(PredicateKind kind);
// The opposite directional kind (kLeftOf <-> kRightOf, kInFrontOf <-> kBehind); other kinds unchanged.
PredicateKind Opposite(PredicateKind kind);

// The axis-aligned areas of the table top each arm reaches with a grasp from above, world, m:
// right {x 0.35..0.80, y -0.60..-0.20}, left mirrored. A goal that needs an object somewhere else
// is rejected at load time.
const std::vector<Zone>& ReachZones();
// The arm whose reach zone holds the world point (x, y), m; nullopt when no arm reaches it.
std::optional<sim::ArmSide> ReachingArm(double x, double y);

// The MJCF file a scenario file names (scene.model, relative to assets/; default
// mjcf/scene.xml), so that the caller can load the SceneModel before LoadScenario. Throws
// InputError for an unreadable file, a YAML syntax error or a bad scene.model.
std::filesystem::path ScenarioModelPath(const std::filesystem::path& path);

// Loads and validates a scenario file against a loaded scene (object names, geometry). Strict:
// unknown keys, wrong types, missing fields, bad names and bad values throw InputError
// "FILE:LINE:COLUMN: what; expected ...".
Scenario LoadScenario(const std::filesystem::path& path, const sim::SceneModel& scene);

// A scenario together with the scene model it names.
struct LoadedScenario {
  std::unique_ptr<sim::SceneModel> model;
  Scenario scenario;
};
// Reads the model path, loads the model, then loads the scenario against it.
LoadedScenario LoadScenarioWithModel(const std::filesystem::path& path);

// A scenario file name under the data directory's scenarios/, e.g. ScenarioPath("default").
std::filesystem::path ScenarioPath(const std::string& name);
// A scenario given as a path, or as a name under scenarios/ ("handover"); throws InputError
// naming both places when it is neither.
std::filesystem::path FindScenario(const std::string& path_or_name);

// Default world-frame position of an object, m: the model's "ready" keyframe placement.
Vec3 KeyframePosition(const sim::SceneModel& scene, int object);

// World z of an object's centre when it rests upright on the table top, m.
double RestingZ(const sim::SceneModel& scene, int object);

// The default layout, without randomisation: every object listed in the scenario plus every
// unlisted object whose keyframe placement is on the table.
std::vector<Placement> DefaultLayout(const Scenario& scenario, const sim::SceneModel& scene);

// The initial layout of a trial: every object listed in the scenario plus every unlisted object
// whose keyframe placement is on the table (objects left on the floor are omitted). Without a
// randomize block the result does not depend on the seed; with one, the same seed gives the same
// layout. Throws InputError if the randomisation cannot satisfy min_separation.
std::vector<Placement> SampleLayout(const Scenario& scenario, const sim::SceneModel& scene,
                                    std::uint64_t seed);

// What is wrong with a layout for a scenario, or nullopt when nothing is: two objects closer than
// the scenario's min_separation (5 cm without randomisation), a drawn object outside its zones,
// or a step's (else the goal's) target, followed in order from this layout, that no arm reaches
// or that the category's arm rule forbids (see Randomization). The message names the objects.
std::optional<std::string> LayoutProblem(const Scenario& scenario, const sim::SceneModel& scene,
                                         const std::vector<Placement>& layout);

// Places each object upright at its position and yaw (SetObjectPose) and calls Forward().
void ApplyLayout(const std::vector<Placement>& layout, const sim::SceneModel& scene,
                 sim::SceneState& state);

}  // namespace kecra::scenario
