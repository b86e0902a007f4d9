#include "kecra/operators/scripted_operator.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "kecra/core/stable_hash.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/units.hpp"
#include "kecra/scenario/predicates.hpp"
#include "kecra/scenario/table1.hpp"

namespace kecra::operators {
namespace {

using scenario::PredicateKind;
using vocab::Arm;

// Replaces every "{key}" of a template with its value.
std::string Fill(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string slot = "{" + key + "}";
    for (std::size_t at = text.find(slot); at != std::string::npos; at = text.find(slot, at + value.size())) {
      text.replace(at, slot.size(), value);
    }
  }
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

// A relation as a person says it about a reference: "on top of the blue cube", "to the left of ...".
std::string RelationPhrase(PredicateKind kind) {
  switch (kind) {
    case PredicateKind::kOnTop: return "on top of";
    case PredicateKind::kLeftOf: return "to the left of";
    case PredicateKind::kRightOf: return "to the right of";
    case PredicateKind::kInFrontOf: return "in front of";
    case PredicateKind::kBehind: return "behind";
    case PredicateKind::kAt: return "at";
    default: return "next to";
  }
}

// What an ambiguous word means, as the operator explains it: "on its left", "behind it, nearer the arms".
std::string MeaningPhrase(PredicateKind kind) {
  switch (kind) {
    case PredicateKind::kLeftOf: return "on its left";
    case PredicateKind::kRightOf: return "on its right";
    case PredicateKind::kInFrontOf: return "in front of it, farther from the arms";
    case PredicateKind::kBehind: return "behind it, on the side nearer the arms";
    default: return "on top of it";
  }
}

// Where an object is relative to where it should be, in the operator's words ("2.5 cm towards the
// arms and 1.0 cm to the right"); `offset` is actual − wanted, world, m.
std::string Where(const Vec3& offset) {
  std::vector<std::string> parts;
  if (std::abs(offset.x()) >= 0.005) {
    parts.push_back(Cm(std::abs(offset.x())) + " cm " + (offset.x() < 0 ? "towards the arms" : "too far out, away from the arms"));
  }
  if (std::abs(offset.y()) >= 0.005) parts.push_back(Cm(std::abs(offset.y())) + " cm " + (offset.y() > 0 ? "to the left" : "to the right"));
  if (parts.empty()) return "within half a centimetre";
  return parts.size() == 1 ? parts[0] : parts[0] + " and " + parts[1];
}

const std::map<TaskProblemKind, std::vector<std::string>>& TaskTemplates() {
  static const std::map<TaskProblemKind, std::vector<std::string>> kTemplates = {
      {TaskProblemKind::kEmptyPlan,
       {"there are no steps in that plan; I need {goal}.", "you haven't planned anything yet: {goal}, please.",
        "the plan is empty. What I want is {goal}."}},
      {TaskProblemKind::kUnknownObject,
       {"there is no {object} on the table.", "I don't see a {object} anywhere; use the objects on the table.",
        "step {n} talks about a {object}, but there isn't one here."}},
      {TaskProblemKind::kUnreachable,
       {"the {arm} arm can't reach the {object}, it's on the {other} side: let the {other} arm pick it{handover_hint}.",
        "step {n} won't work: the {object} is out of the {arm} arm's reach. The {other} arm has to take it{handover_hint}.",
        "the {arm} arm can't get to the {object} on the {other} side; have the {other} arm grab it{handover_hint}."}},
      {TaskProblemKind::kMissingHandover,
       {"you skipped the handover: the {arm} arm has to pass the {object} to the {other} arm, which places it {target}.",
        "the {arm} arm can't reach {target_short}; hand the {object} over to the {other} arm first.",
        "that needs a handover: the {arm} arm can't put the {object} {target} itself, pass it to the {other} arm."}},
      {TaskProblemKind::kNotHeld,
       {"step {n} uses the {object} with the {arm} arm, but the {arm} arm isn't holding it.",
        "in step {n} the {arm} arm has nothing to {action}: it never got the {object}.",
        "the {arm} gripper is empty at step {n}; it has to get the {object} first."}},
      {TaskProblemKind::kPreference,
       {"by {word} I mean {meaning}: put the {object} {want} the {reference}, not {got}.",
        "not quite: when I say {word} I mean {meaning}. The {object} goes {want} the {reference}.",
        "{word} means {meaning} to me, so the {object} should end up {want} the {reference}, not {got}."}},
      {TaskProblemKind::kWrongRelation,
       {"the {object} should go {want} the {reference}, not {got}.",
        "wrong spot: I asked for the {object} {want} the {reference}; the plan puts it {got}.",
        "put the {object} {want} the {reference} instead of {got}."}},
      {TaskProblemKind::kWrongReference,
       {"not the {got}: the {object} goes {want} the {reference}.",
        "wrong reference: I want the {object} {want} the {reference}, not {want} the {got}.",
        "the {object} belongs {want} the {reference}; the plan uses the {got}."}},
      {TaskProblemKind::kWrongObject,
       {"that's the wrong cube: move the {object}, not the {got}.", "I meant the {object}, not the {got}: the {object} goes {want} the {reference}.",
        "the plan moves the {got}, but it's the {object} that should go {want} the {reference}."}},
      {TaskProblemKind::kMissingStep,
       {"you skipped a step: {step} is missing.", "the plan stops short: it still has to {step_verb}.",
        "something's missing: after that, {step_verb}, please."}},
  };
  return kTemplates;
}

}  // namespace

const char* TaskProblemKindName(TaskProblemKind kind) { return NameOf(kTaskProblemKindNames, kind); }

const char* PoseProblemKindName(PoseProblemKind kind) { return NameOf(kPoseProblemKindNames, kind); }

ScriptedOperator::ScriptedOperator(const sim::SceneModel& scene, const scenario::Scenario& scenario, std::uint64_t seed)
    : scene_(scene), scenario_(scenario), seed_(seed), rng_(SeedFor(seed, "operator/" + scenario.name)) {}

std::string ScriptedOperator::Describe() const {
  return "scripted(seed " + std::to_string(seed_) + ", " + scenario_.preferences.Describe() + ")";
}

const std::string& ScriptedOperator::Pick(const std::vector<std::string>& templates) {
  return templates[static_cast<std::size_t>(rng_() % templates.size())];
}

Vec3 ScriptedOperator::SeenPosition(int object, const sim::SceneState* world) const {
  if (world != nullptr) return world->ObjectPose(object).position;
  const std::string& name = scene_.objects()[static_cast<std::size_t>(object)].name;
  for (const scenario::Placement& p : scenario::DefaultLayout(scenario_, scene_)) {
    if (p.object == name) return p.position;
  }
  return scenario::KeyframePosition(scene_, object);
}

std::vector<TaskProblem> ScriptedOperator::CheckTasks(const std::vector<vocab::SubTask>& tasks, const std::string& instruction,
                                                      const sim::SceneState* world) const {
  std::vector<TaskProblem> problems;
  if (tasks.empty()) {
    problems.push_back({TaskProblemKind::kEmptyPlan, -1, "", Arm::kRight, "", "", PredicateKind::kOnTop, ""});
    return problems;
  }
  const auto display = [&](const std::string& body) {
    const auto i = scene_.FindObject(body);
    return i ? scene_.objects()[static_cast<std::size_t>(*i)].display_name : body;
  };
  // Symbolic state: where each object is (world, m) and which arm holds it.
  std::map<int, Vec3> position;
  std::map<int, Arm> holder;
  for (std::size_t i = 0; i < scene_.objects().size(); ++i) {
    position[static_cast<int>(i)] = SeenPosition(static_cast<int>(i), world);
  }
  const auto side = [](const Vec3& p) -> Arm {
    const auto arm = scenario::ReachingArm(p.x(), p.y());
    if (arm) return *arm;
    return p.y() >= 0 ? Arm::kLeft : Arm::kRight;
  };
  const double distance = scenario_.preferences.next_to_distance;
  struct Placed {
    int task;
    int object;
    std::optional<PredicateKind> relation;
    std::string reference;  // display name as written
  };
  std::vector<Placed> placed;
  const auto find = [&](const std::string& name) { return scene_.FindObject(Lower(name)); };

  for (std::size_t n = 0; n < tasks.size(); ++n) {
    const vocab::SubTask& t = tasks[n];
    const int task = static_cast<int>(n);
    const auto object = find(t.object);
    if (!object) {
      problems.push_back({TaskProblemKind::kUnknownObject, task, t.object, t.arm, "", "", PredicateKind::kOnTop, ""});
      continue;
    }
    const std::string name = scene_.objects()[static_cast<std::size_t>(*object)].display_name;
    const bool held_by_arm = holder.count(*object) && holder[*object] == t.arm;
    // A pick (explicit, or implied by a move, a handover or a place of an object nobody holds).
    const auto pick = [&]() {
      if (side(position[*object]) != t.arm) {
        problems.push_back({TaskProblemKind::kUnreachable, task, name, t.arm, "", "", PredicateKind::kOnTop, ""});
        return false;
      }
      holder[*object] = t.arm;
      return true;
    };
    const auto place = [&]() {
      if (!t.relation || !t.reference) return;
      const std::optional<PredicateKind> kind = scenario::KindOf(*t.relation);
      const auto ref = find(*t.reference);
      Vec3 target = position[*object];
      if (ref && kind && *kind == PredicateKind::kOnTop) {
        target = position[*ref] + Vec3(0, 0, 0.05);
      } else if (ref && kind && *kind != PredicateKind::kAt) {
        target = position[*ref] + distance * scenario::WorldDirection(*kind);
      }
      if (ref && side(target) != t.arm) {
        TaskProblem p{TaskProblemKind::kMissingHandover, task, name, t.arm, display(scene_.objects()[static_cast<std::size_t>(*ref)].name),
                      vocab::RelationName(*t.relation), *kind, ""};
        problems.push_back(p);
      }
      position[*object] = target;
      holder.erase(*object);
      placed.push_back({task, *object, kind, ref ? scene_.objects()[static_cast<std::size_t>(*ref)].name : *t.reference});
    };
    switch (t.action) {
      case vocab::Action::kPick:
        if (!held_by_arm) pick();
        break;
      case vocab::Action::kHandover:
        if (!held_by_arm) {
          if (holder.count(*object)) {
            problems.push_back({TaskProblemKind::kNotHeld, task, name, t.arm, "", "handover", PredicateKind::kOnTop, ""});
            break;
          }
          if (!pick()) break;
        }
        holder[*object] = vocab::OtherArm(t.arm);
        break;
      case vocab::Action::kPlace:
        if (!held_by_arm) {
          if (holder.count(*object)) {
            problems.push_back({TaskProblemKind::kNotHeld, task, name, t.arm, "", "place", PredicateKind::kOnTop, ""});
            break;
          }
          if (!pick()) break;
        }
        place();
        break;
      case vocab::Action::kMove:
        if (!held_by_arm && !pick()) break;
        place();
        break;
      case vocab::Action::kRelease:
        for (auto it = holder.begin(); it != holder.end();) it = it->second == t.arm ? holder.erase(it) : std::next(it);
        break;
      case vocab::Action::kReady:
        break;
    }
  }

  // Compare the placements with the relations the instruction asks for, in order.
  const std::string text = Lower(instruction);
  std::size_t cursor = 0;
  for (const scenario::Predicate& want : scenario::RequiredRelations(scenario_)) {
    const auto object = scene_.FindObject(want.objects[0]);
    if (world != nullptr && scenario_.steps.empty() && scenario::EvaluatePredicate(want, scene_, *world).holds) continue;
    const std::string name = display(want.objects[0]);
    const std::string reference = display(want.reference);
    auto it = std::find_if(placed.begin() + static_cast<long>(std::min(cursor, placed.size())), placed.end(),
                           [&](const Placed& p) { return p.object == *object; });
    if (it == placed.end()) {
      // Another object put where this one should go?
      const auto other = std::find_if(placed.begin() + static_cast<long>(std::min(cursor, placed.size())), placed.end(), [&](const Placed& p) {
        return p.reference == want.reference && p.relation == want.kind;
      });
      if (other != placed.end()) {
        problems.push_back({TaskProblemKind::kWrongObject, other->task, name, Arm::kRight, reference,
                            display(scene_.objects()[static_cast<std::size_t>(other->object)].name), want.kind, ""});
      } else {
        problems.push_back({TaskProblemKind::kMissingStep, -1, name, Arm::kRight, reference, "", want.kind, ""});
      }
      continue;
    }
    cursor = static_cast<std::size_t>(it - placed.begin()) + 1;
    if (it->reference != want.reference) {
      problems.push_back({TaskProblemKind::kWrongReference, it->task, name, Arm::kRight, reference, display(it->reference), want.kind, ""});
      continue;
    }
    if (it->relation != want.kind) {
      // Was the relation an ambiguous word of the instruction, read against the preference?
      std::string word;
      for (const char* w : {"beside", "next to", "in front of", "behind"}) {
        if (text.find(w) != std::string::npos && scenario_.preferences.Meaning(w) == want.kind) {
          word = w;
          break;
        }
      }
      const std::string got = it->relation ? RelationPhrase(*it->relation) + std::string(" it") : std::string("there");
      problems.push_back({word.empty() ? TaskProblemKind::kWrongRelation : TaskProblemKind::kPreference, it->task, name, Arm::kRight,
                          reference, got, want.kind, word});
    }
  }
  std::stable_sort(problems.begin(), problems.end(), [](const TaskProblem& a, const TaskProblem& b) {
    // Reach and handover problems first: they make a plan impossible to run at all.
    const auto rank = [](const TaskProblem& p) {
      return p.kind == TaskProblemKind::kUnknownObject || p.kind == TaskProblemKind::kUnreachable ||
                     p.kind == TaskProblemKind::kMissingHandover || p.kind == TaskProblemKind::kNotHeld
                 ? 0
                 : 1;
    };
    return rank(a) < rank(b);
  });
  return problems;
}

std::string ScriptedOperator::Say(const TaskProblem& p) {
  std::map<std::string, std::string> values = {
      {"object", p.object},
      {"arm", vocab::ArmName(p.arm)},
      {"other", vocab::ArmName(vocab::OtherArm(p.arm))},
      {"reference", p.reference},
      {"got", p.got},
      {"want", RelationPhrase(p.want)},
      {"word", "\"" + p.word + "\""},
      {"meaning", MeaningPhrase(p.want)},
      {"n", std::to_string(p.task + 1)},
      {"action", p.got.empty() ? "do" : p.got},
      {"handover_hint", scenario_.category == scenario::Category::kSingleArm ? "" : " and hand it over if it has to cross"},
  };
  if (p.kind == TaskProblemKind::kMissingHandover) {
    values["target"] = RelationPhrase(p.want) + " the " + p.reference;
    values["target_short"] = "the " + p.reference;
    values["want"] = p.got;
  }
  if (p.kind == TaskProblemKind::kEmptyPlan) {
    std::vector<std::string> parts;
    for (const auto& r : scenario::RequiredRelations(scenario_)) {
      const auto a = scene_.FindObject(r.objects[0]);
      const auto b = scene_.FindObject(r.reference);
      parts.push_back("the " + scene_.objects()[static_cast<std::size_t>(*a)].display_name + " " + RelationPhrase(r.kind) +
                      " the " + scene_.objects()[static_cast<std::size_t>(*b)].display_name);
    }
    std::string goal;
    for (std::size_t i = 0; i < parts.size(); ++i) goal += (i == 0 ? "" : ", then ") + parts[i];
    values["goal"] = goal;
  }
  if (p.kind == TaskProblemKind::kMissingStep) {
    values["step"] = "the " + p.object + " " + RelationPhrase(p.want) + " the " + p.reference;
    values["step_verb"] = "put the " + p.object + " " + RelationPhrase(p.want) + " the " + p.reference;
  }
  return Fill(Pick(TaskTemplates().at(p.kind)), values);
}

dialogue::OperatorAnswer ScriptedOperator::ReviewTasks(const dialogue::TaskReview& review) {
  last_task_problems_ = CheckTasks(review.tasks, review.instruction, review.world);
  if (last_task_problems_.empty()) return dialogue::OperatorAnswer::Approve();
  return dialogue::OperatorAnswer::Correct(Say(last_task_problems_.front()));
}

std::vector<PoseProblem> ScriptedOperator::CheckResult(const sim::SceneState& world, const motion::ExecutionReport* execution) {
  std::vector<PoseProblem> out;
  const scenario::GoalResult goal = scenario::EvaluateGoal(scenario_.goal, scene_, world);
  if (goal.all_hold) return out;
  const auto name_of = [&](const std::string& body) {
    const auto i = scene_.FindObject(body);
    return i ? scene_.objects()[static_cast<std::size_t>(*i)].display_name : body;
  };
  const auto pos = [&](const std::string& body) { return world.ObjectPose(*scene_.FindObject(body)).position; };
  const double table = scene_.table_top_z();
  // Objects concerned by failing predicates.
  std::vector<std::string> failing;
  for (std::size_t i = 0; i < goal.results.size(); ++i) {
    if (!goal.results[i].holds) failing.push_back(scenario_.goal[i].objects[0]);
  }
  // A drop reported by the executor, or an object lying off the table, comes first.
  for (const std::string& body : failing) {
    const int index = *scene_.FindObject(body);
    const Vec3 p = pos(body);
    const std::string name = name_of(body);
    if (p.z() < table - 0.02) {
      const std::vector<std::string> t = {"the {o} fell off the table.", "the {o} is on the floor now.",
                                          "you knocked the {o} off the table."};
      out.push_back({PoseProblemKind::kOffTable, name, "", table - p.z(), Vec3::Zero(), Fill(Pick(t), {{"o", name}})});
      return out;
    }
    if (execution != nullptr &&
        std::find(execution->dropped_objects.begin(), execution->dropped_objects.end(), index) != execution->dropped_objects.end()) {
      const std::vector<std::string> t = {"the {o} dropped; pick it up again.", "the {o} slipped out of the gripper, pick it up again and finish.",
                                          "you lost the {o} on the way: it fell, so grab it again."};
      out.push_back({PoseProblemKind::kDropped, name, "", 0.0, Vec3::Zero(), Fill(Pick(t), {{"o", name}})});
      return out;
    }
  }
  for (std::size_t i = 0; i < goal.results.size(); ++i) {
    if (goal.results[i].holds) continue;
    const scenario::Predicate& p = scenario_.goal[i];
    const std::string a = name_of(p.objects[0]);
    PoseProblem problem;
    problem.object = a;
    switch (p.kind) {
      case PredicateKind::kOnTop:
      case PredicateKind::kStacked: {
        std::string upper = p.objects[0], lower = p.reference;
        if (p.kind == PredicateKind::kStacked) {
          for (std::size_t k = 1; k < p.objects.size(); ++k) {
            if (!scenario::OnTop(scene_, world, *scene_.FindObject(p.objects[k]), *scene_.FindObject(p.objects[k - 1]),
                                 p.tolerance, p.vertical_tolerance).holds) {
              upper = p.objects[k];
              lower = p.objects[k - 1];
              break;
            }
          }
        }
        const Vec3 top = pos(lower) + Vec3(0, 0, 0.05);
        const Vec3 off = pos(upper) - top;
        problem.kind = PoseProblemKind::kMissedOnTop;
        problem.object = name_of(upper);
        problem.reference = name_of(lower);
        problem.offset = off;
        problem.distance = off.head<2>().norm();
        const bool on_table = std::abs(pos(upper).z() - (table + 0.025)) < 0.01;
        const std::vector<std::string> t = on_table
            ? std::vector<std::string>{"the {o} isn't on the {r}: it's on the table, {where} of the {r}'s top centre.",
                                       "the {o} ended up on the table instead of on the {r}, {where} off.",
                                       "missed: the {o} sits on the table {where} from where it should be, on top of the {r}."}
            : std::vector<std::string>{"the {o} is {d} cm off the {r}'s top centre, {where}.",
                                       "close, but the {o} sits {where} of the {r}'s top centre.",
                                       "the {o} isn't centred on the {r}: it's {where}."};
        problem.text = Fill(Pick(t), {{"o", problem.object}, {"r", problem.reference}, {"d", Cm(problem.distance)}, {"where", Where(off)}});
        break;
      }
      case PredicateKind::kLeftOf:
      case PredicateKind::kRightOf:
      case PredicateKind::kInFrontOf:
      case PredicateKind::kBehind: {
        const Vec3 u = scenario::WorldDirection(p.kind);
        const Vec3 v(-u.y(), u.x(), 0);
        Vec3 d = pos(p.objects[0]) - pos(p.reference);
        d.z() = 0;
        const double along = d.dot(u), across = d.dot(v);
        const std::string r = name_of(p.reference);
        problem.reference = r;
        const double want = std::clamp(scenario_.preferences.next_to_distance, p.min, p.max);
        std::map<std::string, std::string> values = {{"o", a}, {"r", r}, {"rel", RelationPhrase(p.kind)},
                                                     {"want", Cm(want)}, {"along", Cm(std::abs(along))}};
        problem.offset = d - want * u;
        if (along < 0.01 && std::abs(across) < p.lateral_tolerance + 0.03) {
          problem.kind = PoseProblemKind::kWrongSide;
          problem.distance = std::abs(along);
          values["opp"] = RelationPhrase(scenario::Opposite(p.kind));
          problem.text = Fill(Pick({"wrong side: the {o} is {opp} the {r}; I want it {rel} it, about {want} cm away.",
                                    "the {o} should be {rel} the {r}, but it's {opp} it.",
                                    "that's the other side: move the {o} {rel} the {r}."}),
                              values);
        } else if (along < 0) {  // not there at all (e.g. a later step was not done yet)
          problem.kind = PoseProblemKind::kMissedPoint;
          problem.distance = problem.offset.norm();
          values["away"] = Cm(problem.distance);
          problem.text = Fill(Pick({"the {o} still has to go {rel} the {r}, about {want} cm away; it is {away} cm from there now.",
                                    "not done yet: the {o} belongs {rel} the {r}, about {want} cm away ({away} cm from there now).",
                                    "the {o} isn't where I asked: put it {rel} the {r}, about {want} cm away."}),
                              values);
        } else if (along < p.min) {
          problem.kind = PoseProblemKind::kTooClose;
          problem.distance = p.min - along;
          problem.text = Fill(Pick({"the {o} is only {along} cm {rel} the {r}; I want it about {want} cm away.",
                                    "a bit too close: move the {o} farther {rel} the {r}, to about {want} cm.",
                                    "the {o} is crowding the {r} ({along} cm); give it about {want} cm."}),
                              values);
        } else if (along > p.max) {
          problem.kind = PoseProblemKind::kTooFar;
          problem.distance = along - p.max;
          problem.text = Fill(Pick({"the {o} is {along} cm {rel} the {r}, too far; about {want} cm is what I mean.",
                                    "bring the {o} closer to the {r}: it's {along} cm away, I want about {want} cm.",
                                    "too far: the {o} should be about {want} cm {rel} the {r}, not {along} cm."}),
                              values);
        } else if (std::abs(across) > p.lateral_tolerance) {
          problem.kind = PoseProblemKind::kOffLine;
          problem.distance = std::abs(across) - p.lateral_tolerance;
          values["where"] = Where(across * v);
          problem.text = Fill(Pick({"the {o} is {rel} the {r} but {where} off line with it.",
                                    "line the {o} up with the {r}: it's {where} off."}),
                              values);
        } else {
          problem.kind = PoseProblemKind::kNotOnTable;
          problem.text = Fill(Pick({"the {o} isn't resting on the table.", "put the {o} down flat on the table."}), values);
        }
        break;
      }
      case PredicateKind::kAt: {
        problem.kind = PoseProblemKind::kMissedPoint;
        problem.offset = pos(p.objects[0]) - p.position;
        problem.distance = problem.offset.norm();
        problem.text = Fill(Pick({"the {o} is {d} cm from where I wanted it, {where}.", "the {o} missed its spot: {where}."}),
                            {{"o", a}, {"d", Cm(problem.distance)}, {"where", Where(problem.offset)}});
        break;
      }
      case PredicateKind::kUpright: {
        problem.kind = PoseProblemKind::kTipped;
        const Vec3 z = world.ObjectPose(*scene_.FindObject(p.objects[0])).orientation * Vec3::UnitZ();
        problem.distance = Degrees(std::acos(std::clamp(z.z(), -1.0, 1.0)));
        std::ostringstream deg;
        deg << std::fixed << std::setprecision(0) << problem.distance;
        problem.text = Fill(Pick({"the {o} tipped over ({deg} degrees); stand it up.", "the {o} is lying on its side now, {deg} degrees off upright."}),
                            {{"o", a}, {"deg", deg.str()}});
        break;
      }
      case PredicateKind::kOnTable: {
        problem.kind = PoseProblemKind::kNotOnTable;
        problem.text = Fill(Pick({"the {o} should stay on the table.", "the {o} isn't on the table where it belongs."}), {{"o", a}});
        break;
      }
    }
    out.push_back(problem);
  }
  return out;
}

dialogue::OperatorAnswer ScriptedOperator::ReviewPoses(const dialogue::PoseReview& review) {
  last_pose_problems_.clear();
  if (review.world == nullptr) {
    last_pose_problems_.push_back({PoseProblemKind::kNoWorld, "", "", 0.0, Vec3::Zero(), "I can't see the table; show me the result."});
    return dialogue::OperatorAnswer::Correct(last_pose_problems_.front().text);
  }
  last_pose_problems_ = CheckResult(*review.world, &review.execution);
  if (last_pose_problems_.empty()) return dialogue::OperatorAnswer::Approve();
  return dialogue::OperatorAnswer::Correct(last_pose_problems_.front().text);
}

}  // namespace kecra::operators
