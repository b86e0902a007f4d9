#include "kecra/planner/reference_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "kecra/core/stable_hash.hpp"
#include "kecra/planner/language.hpp"
#include "kecra/planner/prompt.hpp"

namespace kecra::planner {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kPromptPi = 3.1416;     // π as the system prompt writes it (4 decimals)
constexpr double kPromptHalfPi = 1.5708;
constexpr double kShoulderZ = 0.1625;    // m, shoulder height in each arm's base frame
constexpr double kApproach = 0.10;       // m above a grasp or place point
constexpr double kLift = 0.12;           // m above the grasp point after closing
constexpr double kOnTop = 0.052;         // m from a lower cube's centre to the upper one's
constexpr double kTableCentreZ = 0.012;  // m, centre of a cube placed on the table
constexpr double kMaxCompensation = 0.04;  // m: the largest reported miss compensated as a bias
// The handover point (world (0.35, 0, 1.15)) in the right arm's base frame.
constexpr Point kHandoverRight{0.35, 0.5, 0.12};

std::string Other(const std::string& arm) { return arm == "left" ? "right" : "left"; }
int ArmNumber(const std::string& arm) { return arm == "left" ? 1 : 0; }

// A point of the right arm's base frame in `arm`'s base frame (m).
Point InArm(const Point& p, const std::string& arm) {
  return arm == "left" ? Point{p.x, p.y - kBaseSeparation, p.z} : p;
}

// Distance (m) of a point given in the right arm's frame from `arm`'s shoulder.
double FromShoulder(const Point& p, const std::string& arm) {
  const Point q = InArm(p, arm);
  return std::sqrt(q.x * q.x + q.y * q.y + (q.z - kShoulderZ) * (q.z - kShoulderZ));
}

double Round4(double v) {
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

// Centre (right arm's frame, m) where an object placed `relation` the reference at `ref` goes.
Point TargetOf(const std::string& relation, const Point& ref, double offset) {
  if (relation == "on_top") return {ref.x, ref.y, ref.z + kOnTop};
  if (relation == "left_of") return {ref.x, ref.y + offset, kTableCentreZ};
  if (relation == "right_of") return {ref.x, ref.y - offset, kTableCentreZ};
  if (relation == "in_front_of") return {ref.x + offset, ref.y, kTableCentreZ};
  if (relation == "behind") return {ref.x - offset, ref.y, kTableCentreZ};
  return {ref.x, ref.y, kTableCentreZ};  // at
}

// True if the object at `obj` already stands `relation` the reference at `ref` (within 2 cm).
bool AlreadyThere(const std::string& relation, const Point& obj, const Point& ref, double offset) {
  const Point t = TargetOf(relation, ref, offset);
  const double dxy = std::hypot(obj.x - t.x, obj.y - t.y);
  return dxy < 0.02 && std::abs(obj.z - t.z) < 0.015;
}

std::string RelationWords(const std::string& relation) {
  if (relation == "on_top") return "on top of";
  if (relation == "left_of") return "to the left of";
  if (relation == "right_of") return "to the right of";
  if (relation == "in_front_of") return "in front of";
  if (relation == "behind") return "behind";
  return "at the place of";
}

// The deterministic random source of one request.
struct Dice {
  std::uint64_t seed;
  // A choice among `n` options for the decision `label` (same request, same label: same answer).
  std::size_t Pick(std::size_t n, const std::string& label) const {
    std::mt19937_64 rng(SeedFor(seed, label));
    return n == 0 ? 0 : static_cast<std::size_t>(rng() % n);
  }
};

// Everything learned in context: the current feedback overrides the examples'.
struct Context {
  FeedbackKnowledge now;       // the operator feedback of this prompt
  // What the retrieved examples' feedback states in general: preferred readings and distances
  // (the rest of it is about those examples' own scenes).
  FeedbackKnowledge examples;
  std::map<std::string, std::string> example_readings;  // relation group -> relation in an example plan
  std::map<std::string, std::string> reading_source;    // relation group -> the example's instruction
  // The same for an example's move of the same object relative to the same reference, which
  // decides before any other example: "group|object|reference" -> relation, and its source.
  std::map<std::string, std::string> pair_readings;
  std::map<std::string, std::string> pair_source;
};

struct TaskEntry {
  std::string action, object, arm, relation, reference;
};

std::vector<TaskEntry> ReadTasks(const std::string& text) {
  std::vector<TaskEntry> out;
  const std::size_t open = text.find('{');
  const std::size_t close = text.rfind('}');
  if (open == std::string::npos || close == std::string::npos || close < open) return out;
  const auto json = nlohmann::json::parse(text.substr(open, close - open + 1), nullptr, false);
  if (json.is_discarded()) return out;
  const nlohmann::json* list = json.is_object() && json.contains("tasks") ? &json["tasks"] : &json;
  if (!list->is_array()) return out;
  for (const auto& item : *list) {
    if (!item.is_object()) continue;
    const auto get = [&](const char* key) {
      return item.contains(key) && item[key].is_string() ? item[key].get<std::string>() : std::string();
    };
    out.push_back({get("action"), get("object"), get("arm"), get("relation"), get("reference")});
  }
  return out;
}

// A planned move: which arm picks, whether it hands over, which arm places, and where.
struct Unit {
  StepKind kind = StepKind::kMove;
  std::string object, relation, reference, group;
  std::string pick_arm, place_arm;
  bool handover = false;
  bool guess = false;
  std::string note;
};

class Planner {
 public:
  Planner(const Lexicon& lex, const ReferencePlannerOptions& opt, const PromptView& view, Dice dice)
      : lex_(lex), opt_(opt), view_(view), dice_(dice) {
    for (const EnvObject& o : view_.objects) {
      if (o.found) position_[o.name] = o.centre;
    }
  }

  // Reads feedback and examples into the context. Examples are read least similar first, so that
  // the most similar one that says anything about a word (its approved plan's reading, else a
  // preference stated in its feedback) decides it: similarity with object words masked, then
  // with them, then the earlier in the prompt. An example that moved the same object relative to
  // the same reference decides that move before any other.
  void Learn(const std::string& last_object) {
    struct Ranked {
      double masked, plain;
      std::size_t order;
      const PromptExample* example;
    };
    std::vector<Ranked> ranked;
    for (std::size_t i = 0; i < view_.examples.size(); ++i) {
      const PromptExample& ex = view_.examples[i];
      ranked.push_back({InstructionSimilarity(lex_, ex.instruction, view_.instruction),
                        InstructionSimilarity(lex_, ex.instruction, view_.instruction, false), i, &ex});
    }
    std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
      if (a.masked != b.masked) return a.masked < b.masked;
      if (a.plain != b.plain) return a.plain < b.plain;
      return a.order > b.order;
    });
    for (const Ranked& r : ranked) {
      const PromptExample* ex = r.example;
      FeedbackKnowledge own;
      ReadFeedback(lex_, ex->feedback, {}, "", PlanContext{}, own);
      for (const auto& [group, relation] : own.preference) {
        ctx_.examples.preference[group] = relation;
        if (group == "*") continue;
        ctx_.example_readings[group] = relation;
        ctx_.reading_source[group] = ex->instruction;
      }
      for (const auto& [group, metres] : own.distance) ctx_.examples.distance[group] = metres;
      if (ex->tasks_json.empty()) continue;
      const InstructionParse ex_parse = ParseInstruction(lex_, ex->instruction, {});
      std::vector<TaskEntry> placements;
      for (const TaskEntry& t : ReadTasks(ex->tasks_json)) {
        if ((t.action == "place" || t.action == "move") && !t.relation.empty()) placements.push_back(t);
      }
      std::size_t k = 0;
      for (const Step& s : ex_parse.steps) {
        if (s.kind != StepKind::kMove) continue;
        if (k >= placements.size()) break;
        const RelationGroup* g = lex_.FindGroup(s.group);
        if (g && g->readings.size() > 1) {
          ctx_.example_readings[g->group] = placements[k].relation;
          ctx_.reading_source[g->group] = ex->instruction;
          const std::string pair = g->group + "|" + placements[k].object + "|" + placements[k].reference;
          ctx_.pair_readings[pair] = placements[k].relation;
          ctx_.pair_source[pair] = ex->instruction;
        }
        ++k;
      }
    }
    // What is being corrected: at Plan Tasks the rejected plan's relations; at Generate Poses,
    // after an execution, where each placed object stands now against its reference ("the other
    // side" is the side opposite to the one it ended on). The arms are the plan's.
    PlanContext plan;
    const bool executed = !view_.approved_tasks.empty();
    for (const TaskEntry& t : ReadTasks(executed ? view_.approved_tasks : view_.previous_tasks)) {
      if ((t.action == "place" || t.action == "move") && !t.relation.empty()) {
        plan.relation[t.object] = executed ? SideNow(t.object, t.reference).value_or(t.relation) : t.relation;
      }
      if ((t.action == "pick" || t.action == "move") && !plan.arm.count(t.object)) plan.arm[t.object] = t.arm;
    }
    ReadFeedback(lex_, view_.feedback, view_.objects, last_object, plan, ctx_.now);
  }

  // The side of `reference` that `object` stands on in the environment (left_of, right_of,
  // in_front_of or behind, by the larger horizontal offset), or nullopt when either is unknown or
  // the object sits on the reference.
  std::optional<std::string> SideNow(const std::string& object, const std::string& reference) const {
    const auto o = position_.find(object), r = position_.find(reference);
    if (o == position_.end() || r == position_.end()) return std::nullopt;
    const double dx = o->second.x - r->second.x, dy = o->second.y - r->second.y;
    if (std::hypot(dx, dy) < 0.02) return std::nullopt;
    if (std::abs(dy) >= std::abs(dx)) return std::string(dy > 0 ? "left_of" : "right_of");
    return std::string(dx > 0 ? "in_front_of" : "behind");
  }

  // The steps of the instruction: parsed; else its complete moves; else adapted from the most
  // similar example; else a seeded guess. Then what the feedback changes: the object meant
  // instead of the one moved by mistake, and the steps it says are still missing.
  std::vector<Step> Steps() {
    InstructionParse parse = ParseInstruction(lex_, view_.instruction, view_.objects);
    std::vector<Step> steps;
    if (parse.understood) {
      steps = parse.steps;
    } else {
      for (const Step& p : parse.steps) {
        if (!p.guess && p.kind == StepKind::kMove) steps.push_back(p);
      }
      if (steps.empty()) steps = Adapt(parse).value_or(std::vector<Step>{});
    }
    if (steps.empty()) steps = Guess(parse);
    for (Step& s : steps) {
      if (const auto it = ctx_.now.object_for.find(s.object); it != ctx_.now.object_for.end() && it->second != s.reference) {
        s.object = it->second;
        s.note = "the operator meant the " + s.object;
      }
    }
    for (const MissingStep& m : ctx_.now.missing_steps) {
      const bool planned = std::any_of(steps.begin(), steps.end(), [&](const Step& s) {
        return s.kind == StepKind::kMove && s.object == m.object && s.reference == m.reference;
      });
      if (planned || !position_.count(m.object) || !position_.count(m.reference)) continue;
      Step s;
      s.object = m.object;
      s.relation = m.relation;
      s.reference = m.reference;
      s.note = "a step the operator said is missing";
      steps.push_back(s);
    }
    return steps;
  }

  // Whether a relation correction for `object` applies to its move relative to `reference`: a
  // correction that names a reference applies to the move with that reference only (an object
  // moved twice keeps its other move), or to the object's only move (whose reference it changes).
  bool CorrectionApplies(const std::string& object, const std::string& reference, int moves_of_object) const {
    if (!ctx_.now.relation_for.count(object)) return false;
    const auto r = ctx_.now.reference_for.find(object);
    return r == ctx_.now.reference_for.end() || r->second == reference || moves_of_object <= 1;
  }

  // Resolves the relation of a move step (feedback, preferences, examples, seeded choice);
  // `moves_of_object` counts the instruction's moves of the step's object.
  void Resolve(Step& s, std::size_t index, int moves_of_object) const {
    if (s.kind != StepKind::kMove) return;
    if (CorrectionApplies(s.object, s.reference, moves_of_object)) {
      s.relation = ctx_.now.relation_for.at(s.object);
      if (auto r = ctx_.now.reference_for.find(s.object); r != ctx_.now.reference_for.end()) s.reference = r->second;
      s.note = "as the operator corrected";
      return;
    }
    const RelationGroup* g = lex_.FindGroup(s.group);
    if (!g) return;  // the relation came from a direction word, or from an example move without a relation word
    std::vector<std::string> readings;
    for (const std::string& r : g->readings) {
      const auto refused = [&](const FeedbackKnowledge& kb, const std::string& key) {
        const auto it = kb.excluded.find(key);
        return it != kb.excluded.end() && it->second.count(r) > 0;
      };
      if (!refused(ctx_.now, s.object) && !refused(ctx_.now, g->group) && !refused(ctx_.now, "*")) readings.push_back(r);
    }
    if (readings.empty()) readings = g->readings;
    // A preference for any ambiguous word ("I want it on the left") that is among the readings.
    const auto general = [&](const FeedbackKnowledge& kb) -> const std::string* {
      const auto it = kb.preference.find("*");
      return it != kb.preference.end() && g->readings.size() > 1 && std::count(g->readings.begin(), g->readings.end(), it->second)
                 ? &it->second
                 : nullptr;
    };
    if (auto it = ctx_.now.preference.find(g->group); it != ctx_.now.preference.end()) {
      s.relation = it->second;
      s.note = "'" + g->group + "' read as the operator said (" + it->second + ")";
      return;
    }
    if (const std::string* any = general(ctx_.now)) {
      s.relation = *any;
      s.note = "'" + g->group + "' read as the operator prefers (" + *any + ")";
      return;
    }
    if (!s.relation.empty()) {  // adapted from an example: kept unless the operator refused it
      const bool refused = std::count(g->readings.begin(), g->readings.end(), s.relation) > 0 &&
                           std::count(readings.begin(), readings.end(), s.relation) == 0;
      if (!refused) return;
      s.relation.clear();
    }
    if (auto it = ctx_.pair_readings.find(g->group + "|" + s.object + "|" + s.reference); it != ctx_.pair_readings.end()) {
      s.relation = it->second;
      s.note = "'" + g->group + "' read as in the example about the same cubes \"" + ctx_.pair_source.at(it->first) + "\"";
      return;
    }
    if (auto it = ctx_.example_readings.find(g->group); it != ctx_.example_readings.end()) {
      s.relation = it->second;
      s.note = "'" + g->group + "' read as in the example \"" + ctx_.reading_source.at(g->group) + "\"";
      return;
    }
    if (const std::string* any = general(ctx_.examples)) {
      s.relation = *any;
      s.note = "'" + g->group + "' read as an example's operator preferred (" + *any + ")";
      return;
    }
    if (readings.size() == 1) {
      s.relation = readings.front();
      return;
    }
    s.relation = readings[dice_.Pick(readings.size(), "relation/" + std::to_string(index) + "/" + g->group)];
    std::string all;
    for (const auto& r : readings) all += (all.empty() ? "" : ", ") + r;
    s.note = "'" + g->group + "' is ambiguous (" + all + "): chose " + s.relation;
  }

  // Offset (m) between centres for a side relation of `group`.
  double Offset(const std::string& group) const {
    for (const FeedbackKnowledge* kb : {&ctx_.now, &ctx_.examples}) {
      if (auto it = kb->distance.find(group); it != kb->distance.end()) return it->second;
      if (auto it = kb->distance.find("*"); it != kb->distance.end()) return it->second;
    }
    return opt_.side_offset;
  }

  bool Reaches(const std::string& arm, const std::string& object, const Point& p) const {
    if (ctx_.now.unreachable.count({arm, object})) return false;
    return FromShoulder(p, arm) <= opt_.reach;
  }

  // Chooses the arms of a move from the positions `start` (object) and `target` (m, right frame).
  void ChooseArms(Unit& u, const Point& start, const Point& target, bool force_handover) const {
    const std::vector<std::string> arms = {"right", "left"};
    std::optional<std::string> asked = u.pick_arm.empty() ? std::nullopt : std::optional<std::string>(u.pick_arm);
    if (auto it = ctx_.now.arm_for.find(u.object); it != ctx_.now.arm_for.end()) asked = it->second;
    const auto can_pick = [&](const std::string& a) { return Reaches(a, u.object, start); };
    const auto can_place = [&](const std::string& a) { return Reaches(a, u.reference, target); };
    if (force_handover || ctx_.now.force_handover.count(u.object)) {
      std::string giver = asked && can_pick(*asked) ? *asked : (can_pick("right") && !can_place("right") ? "right"
                                                                : can_pick("left") && !can_place("left") ? "left"
                                                                : can_pick("right") ? "right"
                                                                : can_pick("left") ? "left"
                                                                : FromShoulder(start, "right") <= FromShoulder(start, "left") ? "right" : "left");
      u.pick_arm = giver;
      u.place_arm = Other(giver);
      u.handover = true;
      return;
    }
    if (asked && can_pick(*asked)) {
      u.pick_arm = *asked;
      u.place_arm = can_place(*asked) ? *asked : Other(*asked);
      u.handover = u.place_arm != u.pick_arm;
      return;
    }
    std::optional<std::string> both;
    double best = 1e9;
    for (const auto& a : arms) {
      if (can_pick(a) && can_place(a)) {
        const double d = FromShoulder(start, a) + FromShoulder(target, a);
        if (d < best) {
          best = d;
          both = a;
        }
      }
    }
    if (both) {
      u.pick_arm = u.place_arm = *both;
      u.handover = false;
      return;
    }
    for (const auto& a : arms) {
      if (can_pick(a) && can_place(Other(a))) {
        u.pick_arm = a;
        u.place_arm = Other(a);
        u.handover = true;
        return;
      }
    }
    // Nothing fits: the arm nearest the object, flagged.
    u.pick_arm = FromShoulder(start, "right") <= FromShoulder(start, "left") ? "right" : "left";
    u.place_arm = can_place(u.pick_arm) || !can_place(Other(u.pick_arm)) ? u.pick_arm : Other(u.pick_arm);
    u.handover = u.place_arm != u.pick_arm;
    u.guess = true;
    u.note = "no arm plan reaches both the " + u.object + " and its target";
  }

  // Plans arms for every step; a move leaves its object at its target for the later steps (the
  // symbolic plan reasons about where each step leaves things; the poses do not, see Poses).
  std::vector<Unit> PlanUnits(std::vector<Step> steps) {
    std::map<std::string, Point> where = position_;
    std::map<std::string, int> moves;
    for (const Step& s : steps) moves[s.object] += s.kind == StepKind::kMove;
    std::vector<Unit> units;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      Step& s = steps[i];
      Resolve(s, i, moves[s.object]);
      Unit u;
      u.kind = s.kind;
      u.object = s.object;
      u.relation = s.relation;
      u.reference = s.reference;
      u.group = s.group;
      u.guess = s.guess;
      u.note = s.note;
      u.pick_arm = s.arm.value_or("");
      const auto obj = where.find(s.object);
      if (s.kind == StepKind::kMove || s.kind == StepKind::kPick || s.kind == StepKind::kHandover) {
        if (obj == where.end()) {
          u.guess = true;
          if (u.note.empty()) u.note = "no position for the " + s.object;
          u.pick_arm = u.pick_arm.empty() ? (dice_.Pick(2, "arm/" + std::to_string(i)) ? "left" : "right") : u.pick_arm;
          u.place_arm = u.handover ? Other(u.pick_arm) : u.pick_arm;
          u.handover = s.handover;
          if (u.handover) u.place_arm = Other(u.pick_arm);
          units.push_back(u);
          continue;
        }
      }
      if (s.kind == StepKind::kMove) {
        const auto ref = where.find(s.reference);
        if (ref == where.end()) {
          u.guess = true;
          if (u.note.empty()) u.note = "no position for the " + s.reference;
          ChooseArms(u, obj->second, obj->second, s.handover);
        } else {
          const Point target = TargetOf(u.relation, ref->second, Offset(u.group));
          ChooseArms(u, obj->second, target, s.handover);
          where[s.object] = target;
        }
      } else if (s.kind == StepKind::kPick || s.kind == StepKind::kHandover) {
        u.pick_arm = !u.pick_arm.empty() && Reaches(u.pick_arm, u.object, obj->second)
                         ? u.pick_arm
                         : (Reaches("right", u.object, obj->second) ? "right" : "left");
        u.handover = s.kind == StepKind::kHandover;
        u.place_arm = u.handover ? Other(u.pick_arm) : u.pick_arm;
        if (u.handover) where[s.object] = kHandoverRight;
      } else {
        u.pick_arm = u.place_arm = u.pick_arm.empty() ? (units.empty() ? "right" : units.back().place_arm) : u.pick_arm;
      }
      units.push_back(u);
    }
    return units;
  }

  // Task list JSON of planned units.
  std::string TasksJson(const std::vector<Unit>& units) const {
    Json tasks = Json::array();
    for (const Unit& u : units) {
      const std::string flag = u.guess ? "guess: " + (u.note.empty() ? std::string("instruction not understood") : u.note) + "; " : "";
      const auto task = [&](const char* action, const std::string& arm, const std::string& text) {
        Json t;
        t["action"] = action;
        t["object"] = u.object;
        t["arm"] = arm;
        return std::make_pair(t, flag + text);
      };
      std::vector<std::pair<Json, std::string>> out;
      switch (u.kind) {
        case StepKind::kMove:
        case StepKind::kPick:
        case StepKind::kHandover:
          out.push_back(task("pick", u.pick_arm, "pick up the " + u.object + " with the " + u.pick_arm + " arm"));
          if (u.handover) {
            out.push_back(task("handover", u.pick_arm, "hand the " + u.object + " over to the " + u.place_arm + " arm"));
          }
          if (u.kind == StepKind::kMove) {
            auto place = task("place", u.place_arm,
                              "put the " + u.object + " " + RelationWords(u.relation) + " the " + u.reference +
                                  (!u.guess && !u.note.empty() ? " (" + u.note + ")" : ""));
            place.first["relation"] = u.relation;
            place.first["reference"] = u.reference;
            out.push_back(place);
          }
          break;
        case StepKind::kRelease:
          out.push_back(task("release", u.pick_arm, "open the " + u.pick_arm + " gripper"));
          break;
        case StepKind::kReady:
          out.push_back(task("ready", u.pick_arm, "send the " + u.pick_arm + " arm to its ready pose"));
          break;
      }
      for (auto& [t, text] : out) {
        t["description"] = text;
        tasks.push_back(t);
      }
    }
    return Json{{"tasks", tasks}}.dump();
  }

  // Units from an approved task list (Generate Poses).
  std::vector<Unit> UnitsFromTasks(const std::vector<TaskEntry>& tasks) const {
    std::vector<Unit> units;
    std::optional<std::size_t> open;  // index of a unit whose object is held and not yet placed
    const InstructionParse parse = ParseInstruction(lex_, view_.instruction, view_.objects);
    const auto group_of = [&](const std::string& object) {
      for (const Step& s : parse.steps) {
        if (s.object == object && !s.group.empty()) return s.group;
      }
      return std::string();
    };
    std::map<std::string, int> placements;  // place/move tasks per object
    for (const TaskEntry& t : tasks) placements[t.object] += t.action == "place" || t.action == "move";
    for (const TaskEntry& t : tasks) {
      const bool continues = open && units[*open].object == t.object;
      if (t.action == "pick") {
        Unit u;
        u.kind = StepKind::kPick;
        u.object = t.object;
        u.pick_arm = u.place_arm = t.arm;
        units.push_back(u);
        open = units.size() - 1;
      } else if (t.action == "handover") {
        if (!continues) {
          Unit u;
          u.kind = StepKind::kPick;
          u.object = t.object;
          u.pick_arm = t.arm;
          units.push_back(u);
          open = units.size() - 1;
        }
        Unit& u = units[*open];
        u.kind = StepKind::kHandover;
        u.handover = true;
        u.pick_arm = t.arm.empty() ? u.pick_arm : t.arm;
        u.place_arm = Other(u.pick_arm);
      } else if (t.action == "place" || t.action == "move") {
        if (!continues || t.action == "move") {
          Unit u;
          u.object = t.object;
          u.pick_arm = t.arm;
          units.push_back(u);
          open = units.size() - 1;
        }
        Unit& u = units[*open];
        u.kind = StepKind::kMove;
        u.relation = t.relation;
        u.reference = t.reference;
        u.group = group_of(t.object);
        // Feedback given after this task list was approved overrides its relation.
        const RelationGroup* g = lex_.FindGroup(u.group);
        if (CorrectionApplies(u.object, u.reference, placements[u.object])) {
          u.relation = ctx_.now.relation_for.at(u.object);
        } else if (auto p = ctx_.now.preference.find(u.group); g && p != ctx_.now.preference.end()) {
          u.relation = p->second;
        } else if (auto any = ctx_.now.preference.find("*"); g && g->readings.size() > 1 && any != ctx_.now.preference.end()) {
          u.relation = any->second;
        }
        if (!u.handover) {
          u.place_arm = t.arm.empty() ? u.pick_arm : t.arm;
          u.handover = u.place_arm != u.pick_arm;
        }
        open.reset();
      } else if (t.action == "ready" || t.action == "release") {
        Unit u;
        u.kind = t.action == "ready" ? StepKind::kReady : StepKind::kRelease;
        u.pick_arm = u.place_arm = t.arm.empty() ? "right" : t.arm;
        units.push_back(u);
        open.reset();
      }
    }
    return units;
  }

  struct PoseOut {
    Json poses = Json::array();
    std::vector<std::size_t> unit_of;  // unit index of each pose
  };

  // Pose list of units, every pose written from the positions the prompt's environment gives
  // (never from where earlier units leave things): the one rule of every prompt that asks for
  // poses. Moves the environment shows done already are skipped while another remains.
  PoseOut Poses(const std::vector<Unit>& units, double z_floor) const {
    PoseOut out;
    std::size_t current = 0;
    const auto pose = [&](const Point& p, double roll, double pitch, double yaw, const std::string& arm, int gripper) {
      out.poses.push_back(Json::array({Round4(p.x), Round4(p.y), Round4(std::max(p.z, z_floor)), Round4(roll),
                                       Round4(pitch), Round4(yaw), ArmNumber(arm), gripper}));
      out.unit_of.push_back(current);
    };
    const auto ready = [&](const std::string& arm, int gripper) {
      out.poses.push_back(Json::array({0, 0, 0, 0, 0, 0, ArmNumber(arm), gripper}));
      out.unit_of.push_back(current);
    };
    const auto up = [](Point p, double dz) { return Point{p.x, p.y, p.z + dz}; };
    std::vector<bool> done(units.size(), false);
    for (std::size_t i = 0; i < units.size(); ++i) {
      const Unit& u = units[i];
      const auto o = position_.find(u.object), r = position_.find(u.reference);
      if (u.kind == StepKind::kMove && o != position_.end() && r != position_.end() &&
          !ctx_.now.target_shift.count(u.object) && !ctx_.now.shortfall.count(u.object)) {
        done[i] = AlreadyThere(u.relation, o->second, r->second, Offset(u.group));
      }
    }
    // After an execution, the correction says what is wrong: moves of objects it is not about
    // stand as they were executed ("you put the blue cube next to the red cube" redoes the blue
    // cube's move only), as long as something remains.
    if (!view_.approved_tasks.empty() && !view_.feedback.empty() && !ctx_.now.last_line_objects.empty()) {
      std::vector<bool> focused = done;
      for (std::size_t i = 0; i < units.size(); ++i) {
        if (units[i].kind == StepKind::kMove && !ctx_.now.last_line_objects.count(units[i].object)) focused[i] = true;
      }
      if (!std::all_of(focused.begin(), focused.end(), [](bool d) { return d; })) done = focused;
    }
    if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) done.assign(units.size(), false);
    for (std::size_t i = 0; i < units.size(); ++i) {
      current = i;
      const Unit& u = units[i];
      if (done[i]) continue;
      if (u.kind == StepKind::kReady || u.kind == StepKind::kRelease) {
        if (u.kind == StepKind::kReady || i == 0 || units[i - 1].kind != StepKind::kMove) ready(u.pick_arm, 0);
        continue;
      }
      const auto o = position_.find(u.object);
      if (o == position_.end()) continue;  // nothing known to pick
      const Point start = o->second;
      const double yaw = u.handover ? kPromptHalfPi : 0.0;
      // Pick: above (centre z + 0.10) open, down and close, lift to centre z + 0.12.
      const Point s = InArm(start, u.pick_arm);
      pose(up(s, kApproach), 0, kPromptPi, yaw, u.pick_arm, 0);
      pose(s, 0, kPromptPi, yaw, u.pick_arm, 1);
      pose(up(s, kLift), 0, kPromptPi, yaw, u.pick_arm, 1);
      if (u.handover) {
        const Point hg = InArm(kHandoverRight, u.pick_arm), hr = InArm(kHandoverRight, u.place_arm);
        pose(hg, -kPromptHalfPi, 0, kPromptHalfPi, u.pick_arm, 1);
        pose(up(hr, kApproach), 0, kPromptPi, 0, u.place_arm, 0);
        pose(hr, 0, kPromptPi, 0, u.place_arm, 1);
        pose(hg, -kPromptHalfPi, 0, kPromptHalfPi, u.pick_arm, 0);
        pose(Point{hg.x + kApproach, hg.y, hg.z}, -kPromptHalfPi, 0, kPromptHalfPi, u.pick_arm, 0);
        ready(u.pick_arm, 0);
        pose(up(hr, kApproach), 0, kPromptPi, 0, u.place_arm, 1);
      }
      if (u.kind != StepKind::kMove) continue;
      const auto r = position_.find(u.reference);
      if (r == position_.end()) continue;
      Point target = TargetOf(u.relation, r->second, Offset(u.group));
      // A small miss the operator reports is a bias to compensate; a large one (the object put in
      // the wrong place altogether) is not: the target from the environment stands.
      if (auto it = ctx_.now.target_shift.find(u.object);
          it != ctx_.now.target_shift.end() && std::hypot(it->second.x, it->second.y) <= kMaxCompensation) {
        target.x += it->second.x;
        target.y += it->second.y;
      }
      if (auto it = ctx_.now.shortfall.find(u.object); it != ctx_.now.shortfall.end()) {
        const double dx = target.x - start.x, dy = target.y - start.y, n = std::hypot(dx, dy);
        if (n > 1e-6) {
          target.x += dx / n * it->second;
          target.y += dy / n * it->second;
        }
      }
      // Place: above (target + 0.10) closed, down, open, up by 0.10, ready.
      const Point t = InArm(target, u.place_arm);
      pose(up(t, kApproach), 0, kPromptPi, 0, u.place_arm, 1);
      pose(t, 0, kPromptPi, 0, u.place_arm, 1);
      pose(t, 0, kPromptPi, 0, u.place_arm, 0);
      pose(up(t, kApproach), 0, kPromptPi, 0, u.place_arm, 0);
      ready(u.place_arm, 0);
    }
    if (out.poses.empty()) {
      current = 0;
      ready("right", 0);
    }
    return out;
  }

  // The poses are written from the environment given: a move whose arms cannot reach where the
  // environment has its object, or its target, now (the task list was planned for other
  // positions) gets the arms that do, as a model reading the environment would choose.
  void FitArmsToEnvironment(std::vector<Unit>& units) const {
    for (Unit& u : units) {
      if (u.kind != StepKind::kMove) continue;
      const auto o = position_.find(u.object), r = position_.find(u.reference);
      if (o == position_.end() || r == position_.end()) continue;
      const Point target = TargetOf(u.relation, r->second, Offset(u.group));
      if (Reaches(u.pick_arm, u.object, o->second) && Reaches(u.place_arm, u.reference, target)) continue;
      const bool forced = ctx_.now.force_handover.count(u.object) > 0;
      u.pick_arm.clear();
      ChooseArms(u, o->second, target, forced);
    }
  }

  // Re-plans the arms of unit `u` by reach from the prompt's positions; `round` > 1 swaps them.
  void Replan(Unit& u, int round) const {
    const auto o = position_.find(u.object), r = position_.find(u.reference);
    if (o == position_.end()) return;
    const Point target = r == position_.end() ? o->second : TargetOf(u.relation, r->second, Offset(u.group));
    const std::string before_pick = u.pick_arm;
    u.pick_arm.clear();
    ChooseArms(u, o->second, target, false);
    if (round > 1) {  // the reach model was wrong once already: try the other combination
      if (u.handover) {
        u.pick_arm = u.place_arm = u.pick_arm == before_pick ? Other(before_pick) : u.pick_arm;
        u.handover = false;
      } else {
        u.pick_arm = before_pick.empty() ? "right" : before_pick;
        u.place_arm = Other(u.pick_arm);
        u.handover = true;
      }
    }
  }

  std::string GeneratePoses() {
    std::vector<Unit> units = UnitsFromTasks(ReadTasks(view_.approved_tasks));
    if (units.empty()) units = UnitsFromTasks(ReadTasks(PlanTasks()));
    return FixLoop(units);
  }

  // One shot: the task list Plan Tasks would write, then its poses by the same rule as Generate
  // Poses (so the same environment, tasks and feedback give the same poses in both prompts).
  std::string PromptOnly() { return FixLoop(UnitsFromTasks(ReadTasks(PlanTasks()))); }

  std::string PlanTasks() { return TasksJson(PlanUnits(Steps())); }

  std::string LastObject() const {
    const InstructionParse parse = ParseInstruction(lex_, view_.instruction, view_.objects);
    return parse.steps.empty() ? std::string() : parse.steps.back().object;
  }

 private:
  // Writes the poses, then replays each fix round: the problems name pose indices of the
  // previous answer, which map back to the units that produced them.
  std::string FixLoop(std::vector<Unit> units) {
    FitArmsToEnvironment(units);
    double z_floor = -1.0;
    std::map<std::size_t, int> replans;
    PoseOut out = Poses(units, z_floor);
    for (const auto& problems : view_.fix_rounds) {
      for (const std::string& line : problems) {
        const std::size_t at = line.find("pose ");
        if (at == std::string::npos) continue;
        char* end = nullptr;
        const long index = std::strtol(line.c_str() + at + 5, &end, 10);
        if (end == line.c_str() + at + 5 || index < 0 || static_cast<std::size_t>(index) >= out.unit_of.size()) continue;
        const std::size_t unit = out.unit_of[static_cast<std::size_t>(index)];
        if (line.find("below the lowest") != std::string::npos) {
          // "z = 0.001 m puts the TCP 0.4 cm below ...": raise every pose to clear the table.
          const std::size_t z = line.find("z = ");
          const double zv = z == std::string::npos ? 0.0 : std::strtod(line.c_str() + z + 4, nullptr);
          const std::size_t cm = line.find(" cm below");
          double deficit = 0.01;
          if (cm != std::string::npos) {
            std::size_t s = cm;
            while (s > 0 && (std::isdigit(static_cast<unsigned char>(line[s - 1])) || line[s - 1] == '.')) --s;
            deficit = std::strtod(line.c_str() + s, nullptr) / 100.0;
          }
          z_floor = std::max(z_floor, zv + deficit + 0.003);
        } else if (line.find("workspace") != std::string::npos || line.find("inverse-kinematics") != std::string::npos ||
                   line.find("reach") != std::string::npos) {
          if (unit < units.size() && !units[unit].object.empty()) Replan(units[unit], ++replans[unit]);
        }
      }
      out = Poses(units, z_floor);
    }
    return Json{{"poses", out.poses}}.dump();
  }

  // Steps from the most similar example with a task list, its objects mapped onto the objects
  // of this instruction in order of mention.
  std::optional<std::vector<Step>> Adapt(const InstructionParse& parse) const {
    const PromptExample* best = nullptr;
    double best_sim = opt_.example_similarity;
    for (const PromptExample& ex : view_.examples) {
      if (ex.tasks_json.empty()) continue;
      const double sim = InstructionSimilarity(lex_, ex.instruction, view_.instruction);
      if (sim >= best_sim + (best ? 1e-12 : 0.0)) {
        best = &ex;
        best_sim = sim;
      }
    }
    if (!best) return std::nullopt;
    const InstructionParse ex_parse = ParseInstruction(lex_, best->instruction, {});
    std::map<std::string, std::string> mapping;
    for (std::size_t i = 0; i < ex_parse.mentions.size() && i < parse.mentions.size(); ++i) {
      mapping[ex_parse.mentions[i]] = parse.mentions[i];
    }
    const auto map = [&](const std::string& name) {
      const auto it = mapping.find(name);
      return it == mapping.end() ? name : it->second;
    };
    // The example's moves in order, for the relation word each was written with.
    std::vector<std::string> groups;
    for (const Step& e : ex_parse.steps) {
      if (e.kind == StepKind::kMove) groups.push_back(e.group);
    }
    std::vector<Step> steps;
    for (const TaskEntry& t : ReadTasks(best->tasks_json)) {
      if (t.action != "place" && t.action != "move") continue;
      Step s;
      s.kind = StepKind::kMove;
      if (steps.size() < groups.size() && ex_parse.understood) s.group = groups[steps.size()];
      s.object = map(t.object);
      s.relation = t.relation;
      s.reference = map(t.reference);
      s.note = "adapted from the example \"" + best->instruction + "\"";
      if (!position_.count(s.object) || !position_.count(s.reference)) {
        s.guess = true;
        s.note += ", but its objects do not match this scene";
      }
      steps.push_back(s);
    }
    if (steps.empty()) return std::nullopt;
    return steps;
  }

  // A seeded best guess: the objects mentioned (else seeded ones), a seeded relation.
  std::vector<Step> Guess(const InstructionParse& parse) const {
    std::vector<std::string> found;
    for (const EnvObject& o : view_.objects) {
      if (o.found) found.push_back(o.name);
    }
    std::vector<std::string> names;
    for (const std::string& m : parse.mentions) {
      if (position_.count(m)) names.push_back(m);
    }
    Step s;
    s.kind = StepKind::kMove;
    s.guess = true;
    s.note = "instruction not understood";
    if (found.empty()) {
      s.kind = StepKind::kReady;
      s.object = "";
      s.arm = "right";
      s.note = "instruction not understood and no object in the environment description";
      return {s};
    }
    s.object = !names.empty() ? names[0] : found[dice_.Pick(found.size(), "guess/object")];
    std::vector<std::string> others;
    for (const auto& n : (names.size() > 1 ? names : found)) {
      if (n != s.object) others.push_back(n);
    }
    if (others.empty()) {
      s.kind = StepKind::kPick;
      return {s};
    }
    s.reference = others[dice_.Pick(others.size(), "guess/reference")];
    static const std::vector<std::string> kGuessRelations = {"on_top", "left_of", "right_of", "in_front_of", "behind"};
    s.relation = kGuessRelations[dice_.Pick(kGuessRelations.size(), "guess/relation")];
    return {s};
  }

  const Lexicon& lex_;
  const ReferencePlannerOptions& opt_;
  const PromptView& view_;
  Dice dice_;
  Context ctx_;
  std::map<std::string, Point> position_;  // found objects' centres, right arm's frame, m
};

std::int64_t EstimateTokens(const std::string& text) {
  return static_cast<std::int64_t>((text.size() + 3) / 4);  // ~4 characters per token
}

}  // namespace

ReferencePlanner::ReferencePlanner(ReferencePlannerOptions options)
    : options_(std::move(options)),
      lexicon_(LoadLexicon(options_.lexicon.empty() ? DefaultLexiconPath() : options_.lexicon)) {}

std::string ReferencePlanner::Answer(const llm::ChatRequest& request) const {
  PromptView view = ReadPrompt(request);
  if (view.kind == PromptKind::kUnknown) {
    // No "## Instruction" section: read the last user message as the instruction.
    for (const auto& m : request.messages) {
      if (m.role == llm::Role::kUser) view.instruction = m.content;
      if (m.role == llm::Role::kSystem && m.content.find("\"poses\"") != std::string::npos) {
        view.kind = PromptKind::kPromptOnly;
      }
    }
    if (view.kind == PromptKind::kUnknown) view.kind = PromptKind::kPlanTasks;
    view.fix_rounds.clear();
    view.content_text = view.instruction;
  }
  const std::uint64_t base = request.seed ? static_cast<std::uint64_t>(*request.seed) : options_.seed;
  Planner planner(lexicon_, options_, view, Dice{SeedFor(base, view.content_text)});
  planner.Learn(planner.LastObject());
  switch (view.kind) {
    case PromptKind::kGeneratePoses: return planner.GeneratePoses();
    case PromptKind::kPromptOnly: return planner.PromptOnly();
    default: return planner.PlanTasks();
  }
}

llm::ChatResponse ReferencePlanner::Complete(const llm::ChatRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  request.Validate();
  llm::ChatResponse response;
  response.text = Answer(request);
  response.finish_reason = "stop";
  response.model = kReferencePlannerModel;
  for (const auto& m : request.messages) response.usage.prompt_tokens += EstimateTokens(m.content);
  response.usage.completion_tokens = EstimateTokens(response.text);
  response.usage.total_tokens = response.usage.prompt_tokens + response.usage.completion_tokens;
  response.attempts = 1;
  response.latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return response;
}

std::string ReferencePlanner::Describe() const {
  return std::string("reference planner (") + kReferencePlannerModel + ", seed " + std::to_string(options_.seed) + ", lexicon " +
         (options_.lexicon.empty() ? std::string("assets/planner/lexicon.yaml") : options_.lexicon.string()) + ")";
}

std::unique_ptr<llm::ChatModel> MakeReferencePlanner(std::uint64_t seed) {
  ReferencePlannerOptions options;
  options.seed = seed;
  return std::make_unique<ReferencePlanner>(options);
}

}  // namespace kecra::planner
