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

bool IsDirection(PredicateKind kind) { return scenario::WorldDirection(kind) != Vec3::Zero(); }

}  // namespace

const char* TaskProblemKindName(TaskProblemKind kind) { return NameOf(kTaskProblemKindNames, kind); }

const char* PoseProblemKindName(PoseProblemKind kind) { return NameOf(kPoseProblemKindNames, kind); }

ScriptedOperator::ScriptedOperator(const sim::SceneModel& scene, const scenario::Scenario& scenario, std::uint64_t seed)
    : scene_(scene), scenario_(scenario), book_(Phrasebook::Default()), seed_(seed), rng_(SeedFor(seed, "operator/" + scenario.name)) {}

std::string ScriptedOperator::Say(const std::string& kind, const std::map<std::string, std::string>& values) {
  return FillTemplate(Pick(book_.Templates(kind)), values);
}

std::string ScriptedOperator::Rel(PredicateKind kind) { return Pick(book_.RelationPhrases(kind)); }

std::string ScriptedOperator::Where(const Vec3& offset) {
  std::vector<std::string> parts;
  if (std::abs(offset.x()) >= 0.005) {
    parts.push_back(FillTemplate(Pick(book_.Templates(offset.x() < 0 ? "where_towards_arms" : "where_away_from_arms")),
                                 {{"d", Cm(std::abs(offset.x()))}}));
  }
  if (std::abs(offset.y()) >= 0.005) {
    parts.push_back(FillTemplate(Pick(book_.Templates(offset.y() > 0 ? "where_left" : "where_right")), {{"d", Cm(std::abs(offset.y()))}}));
  }
  for (std::string& part : parts) part[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(part[0])));
  if (parts.empty()) return "within half a centimetre";
  return parts.size() == 1 ? parts[0] : parts[0] + " and " + parts[1];
}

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
    problems.push_back({TaskProblemKind::kEmptyPlan, -1, "", Arm::kRight, "", "", PredicateKind::kOnTop, "", std::nullopt});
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
      problems.push_back({TaskProblemKind::kUnknownObject, task, t.object, t.arm, "", "", PredicateKind::kOnTop, "", std::nullopt});
      continue;
    }
    const std::string name = scene_.objects()[static_cast<std::size_t>(*object)].display_name;
    const bool held_by_arm = holder.count(*object) && holder[*object] == t.arm;
    // A pick (explicit, or implied by a move, a handover or a place of an object nobody holds).
    const auto pick = [&]() {
      if (side(position[*object]) != t.arm) {
        problems.push_back({TaskProblemKind::kUnreachable, task, name, t.arm, "", "", PredicateKind::kOnTop, "", std::nullopt});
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
                      vocab::RelationName(*t.relation), *kind, "", std::nullopt};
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
            problems.push_back({TaskProblemKind::kNotHeld, task, name, t.arm, "", "handover", PredicateKind::kOnTop, "", std::nullopt});
            break;
          }
          if (!pick()) break;
        }
        holder[*object] = vocab::OtherArm(t.arm);
        break;
      case vocab::Action::kPlace:
        if (!held_by_arm) {
          if (holder.count(*object)) {
            problems.push_back({TaskProblemKind::kNotHeld, task, name, t.arm, "", "place", PredicateKind::kOnTop, "", std::nullopt});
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
                            display(scene_.objects()[static_cast<std::size_t>(other->object)].name), want.kind, "", std::nullopt});
      } else {
        problems.push_back({TaskProblemKind::kMissingStep, -1, name, Arm::kRight, reference, "", want.kind, "", std::nullopt});
      }
      continue;
    }
    cursor = static_cast<std::size_t>(it - placed.begin()) + 1;
    if (it->reference != want.reference) {
      problems.push_back({TaskProblemKind::kWrongReference, it->task, name, Arm::kRight, reference, display(it->reference), want.kind, "", std::nullopt});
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
      problems.push_back({word.empty() ? TaskProblemKind::kWrongRelation : TaskProblemKind::kPreference, it->task, name,
                          Arm::kRight, reference, "", want.kind, word, it->relation});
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
  const std::string got = p.got_kind ? Rel(*p.got_kind) + " it" : (p.kind == TaskProblemKind::kPreference ? "there" : p.got);
  std::map<std::string, std::string> values = {
      {"object", p.object},
      {"arm", vocab::ArmName(p.arm)},
      {"other", vocab::ArmName(vocab::OtherArm(p.arm))},
      {"reference", p.reference},
      {"got", got},
      {"want", Rel(p.want)},
      {"word", "\"" + p.word + "\""},
      {"meaning", Pick(book_.Meanings(p.want))},
      {"n", std::to_string(p.task + 1)},
  };
  switch (p.kind) {
    case TaskProblemKind::kEmptyPlan: {
      std::vector<std::string> parts;
      for (const auto& r : scenario::RequiredRelations(scenario_)) {
        const auto a = scene_.FindObject(r.objects[0]);
        const auto b = scene_.FindObject(r.reference);
        parts.push_back("the " + scene_.objects()[static_cast<std::size_t>(*a)].display_name + " " + Rel(r.kind) + " the " +
                        scene_.objects()[static_cast<std::size_t>(*b)].display_name);
      }
      values["goal"] = Join(parts, ", then ");
      return Say("empty_plan", values);
    }
    case TaskProblemKind::kUnknownObject: return Say("unknown_object", values);
    case TaskProblemKind::kUnreachable: {
      const std::string text = Say("unreachable", values);
      if (scenario_.category == scenario::Category::kSingleArm) return text;
      return text + " " + FillTemplate(Pick(book_.Templates("reach_handover_hint")), {});
    }
    case TaskProblemKind::kMissingHandover:
      values["target"] = Rel(p.want) + " the " + p.reference;
      return Say("missing_handover", values);
    case TaskProblemKind::kNotHeld: return Say("not_held", values);
    case TaskProblemKind::kPreference: return Say("preference", values);
    case TaskProblemKind::kWrongRelation: {
      const bool other_side = p.got_kind && IsDirection(p.want) && *p.got_kind == scenario::Opposite(p.want);
      return Say(other_side && rng_() % 2 == 0 ? "wrong_side_of_reference" : "wrong_relation", values);
    }
    case TaskProblemKind::kWrongReference: return Say("wrong_reference", values);
    case TaskProblemKind::kWrongObject: return Say("wrong_object", values);
    case TaskProblemKind::kMissingStep: {
      const std::string relation = Rel(p.want);
      values["step"] = "the " + p.object + " " + relation + " the " + p.reference;
      values["step_verb"] = "put the " + p.object + " " + relation + " the " + p.reference;
      return Say("missing_step", values);
    }
  }
  return "";
}

void ScriptedOperator::Reseed(const char* stage, int round) {
  rng_.seed(SeedFor(seed_, "operator/" + scenario_.name + "/" + stage + "/" + std::to_string(round)));
}

dialogue::OperatorAnswer ScriptedOperator::ReviewTasks(const dialogue::TaskReview& review) {
  Reseed("tasks", review.round);
  last_task_problems_ = CheckTasks(review.tasks, review.instruction, review.world);
  if (last_task_problems_.empty()) return {true, Say("approve_tasks", {}), std::nullopt};
  return dialogue::OperatorAnswer::Correct(Say(last_task_problems_.front()));
}

std::vector<PoseProblem> ScriptedOperator::CheckResult(const sim::SceneState& world, const motion::ExecutionReport* execution) {
  std::vector<PoseProblem> out;
  const scenario::GoalResult goal = scenario::EvaluateGoal(scenario_.goal, scene_, world);
  const auto name_of = [&](const std::string& body) {
    const auto i = scene_.FindObject(body);
    return i ? scene_.objects()[static_cast<std::size_t>(*i)].display_name : body;
  };
  if (goal.all_hold) {
    // The end looks right, but the operator saw a cube of an earlier step drop on the way and that
    // step does not hold now: it was never done. It asks for that step again.
    for (std::size_t k = 0; execution != nullptr && k + 1 < scenario_.steps.size(); ++k) {
      for (const scenario::Predicate& p : scenario_.steps[k].predicates) {
        const int subject = *scene_.FindObject(p.objects[0]);
        const bool dropped = std::find(execution->dropped_objects.begin(), execution->dropped_objects.end(), subject) !=
                             execution->dropped_objects.end();
        if (!dropped || scenario::EvaluatePredicate(p, scene_, world).holds || p.reference.empty()) continue;
        const std::string step = "the " + name_of(p.objects[0]) + " " + Rel(p.kind) + " the " + name_of(p.reference);
        const std::string verb = "put " + step;
        out.push_back({PoseProblemKind::kStepUndone, name_of(p.objects[0]), name_of(p.reference), 0.0, Vec3::Zero(),
                       Say("missing_step", {{"step", step}, {"step_verb", verb}})});
        return out;
      }
    }
    return out;
  }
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
      out.push_back({PoseProblemKind::kOffTable, name, "", table - p.z(), Vec3::Zero(), Say("off_table", {{"o", name}})});
      return out;
    }
    if (execution != nullptr &&
        std::find(execution->dropped_objects.begin(), execution->dropped_objects.end(), index) != execution->dropped_objects.end()) {
      out.push_back({PoseProblemKind::kDropped, name, "", 0.0, Vec3::Zero(), Say("dropped", {{"o", name}})});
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
        problem.text = Say(on_table ? "missed_on_top_table" : "missed_on_top_offset",
                           {{"o", problem.object}, {"r", problem.reference}, {"d", Cm(problem.distance)}, {"where", Where(off)}});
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
        std::map<std::string, std::string> values = {{"o", a}, {"r", r}, {"rel", Rel(p.kind)},
                                                     {"want", Cm(want)}, {"along", Cm(std::abs(along))}};
        problem.offset = d - want * u;
        if (along < 0.01 && std::abs(across) < p.lateral_tolerance + 0.03) {
          problem.kind = PoseProblemKind::kWrongSide;
          problem.distance = std::abs(along);
          values["opp"] = Rel(scenario::Opposite(p.kind));
          problem.text = Say("wrong_side", values);
        } else if (along < 0) {  // not there at all (e.g. a later step was not done yet)
          problem.kind = PoseProblemKind::kMissedPoint;
          problem.distance = problem.offset.norm();
          values["away"] = Cm(problem.distance);
          problem.text = Say("step_to_do", values);
        } else if (along < p.min) {
          problem.kind = PoseProblemKind::kTooClose;
          problem.distance = p.min - along;
          problem.text = Say("too_close", values);
        } else if (along > p.max) {
          problem.kind = PoseProblemKind::kTooFar;
          problem.distance = along - p.max;
          problem.text = Say("too_far", values);
        } else if (std::abs(across) > p.lateral_tolerance) {
          problem.kind = PoseProblemKind::kOffLine;
          problem.distance = std::abs(across) - p.lateral_tolerance;
          values["where"] = Where(across * v);
          problem.text = Say("off_line", values);
        } else {
          problem.kind = PoseProblemKind::kNotOnTable;
          problem.text = Say("not_on_table", values);
        }
        break;
      }
      case PredicateKind::kAt: {
        problem.kind = PoseProblemKind::kMissedPoint;
        problem.offset = pos(p.objects[0]) - p.position;
        problem.distance = problem.offset.norm();
        problem.text = Say("missed_point", {{"o", a}, {"d", Cm(problem.distance)}, {"where", Where(problem.offset)}});
        break;
      }
      case PredicateKind::kUpright: {
        problem.kind = PoseProblemKind::kTipped;
        const Vec3 z = world.ObjectPose(*scene_.FindObject(p.objects[0])).orientation * Vec3::UnitZ();
        problem.distance = Degrees(std::acos(std::clamp(z.z(), -1.0, 1.0)));
        std::ostringstream deg;
        deg << std::fixed << std::setprecision(0) << problem.distance;
        problem.text = Say("tipped", {{"o", a}, {"deg", deg.str()}});
        break;
      }
      case PredicateKind::kOnTable: {
        problem.kind = PoseProblemKind::kNotOnTable;
        problem.text = Say("not_on_table", {{"o", a}});
        break;
      }
    }
    out.push_back(problem);
  }
  return out;
}

dialogue::OperatorAnswer ScriptedOperator::ReviewPoses(const dialogue::PoseReview& review) {
  Reseed("poses", review.round);
  last_pose_problems_.clear();
  if (review.world == nullptr) {
    last_pose_problems_.push_back({PoseProblemKind::kNoWorld, "", "", 0.0, Vec3::Zero(), "I can't see the table; show me the result."});
    return dialogue::OperatorAnswer::Correct(last_pose_problems_.front().text);
  }
  last_pose_problems_ = CheckResult(*review.world, &review.execution);
  if (last_pose_problems_.empty()) return {true, Say("approve_result", {}), std::nullopt};
  return dialogue::OperatorAnswer::Correct(last_pose_problems_.front().text);
}

}  // namespace kecra::operators
