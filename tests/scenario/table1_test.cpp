// The Table 1 families load, each has five distinct variants, trial selection is deterministic,
// and broken files fail at load time with the file and line.
#include "kecra/scenario/table1.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "kecra/core/error.hpp"
#include "load_errors.hpp"

namespace kecra::scenario {
namespace {

namespace fs = std::filesystem;
using testing::Data;
using testing::ErrorOf;
using testing::ExpectError;
using testing::Scene;


const std::vector<Scenario>& Families(Category category) {
  static std::map<Category, std::vector<Scenario>> cache;
  auto it = cache.find(category);
  if (it == cache.end()) it = cache.emplace(category, LoadCategory(CategoryDir(category), Scene())).first;
  return it->second;
}

constexpr Category kCategories[] = {Category::kSingleArm, Category::kCrossArm, Category::kLongHorizon};

TEST(Table1Test, EveryCategoryHasAtLeastTwentyFamiliesOfFiveVariants) {
  for (Category c : kCategories) {
    SCOPED_TRACE(CategoryName(c));
    const auto& families = Families(c);
    EXPECT_GE(families.size(), 20u);
    std::set<std::string> names;
    for (const Scenario& s : families) {
      SCOPED_TRACE(s.name);
      ASSERT_TRUE(s.category);
      EXPECT_EQ(*s.category, c);
      EXPECT_TRUE(names.insert(s.family).second) << "family name twice";
      ASSERT_EQ(s.instructions.size(), 5u);
      EXPECT_EQ(std::set<std::string>(s.instructions.begin(), s.instructions.end()).size(), 5u);
      EXPECT_TRUE(s.randomize) << "Table 1 layouts are randomised";
      EXPECT_FALSE(s.goal.empty());
      if (c == Category::kLongHorizon) {
        EXPECT_GE(s.steps.size(), 2u);
      }
      for (std::uint64_t seed = 0; seed < 5; ++seed) EXPECT_NO_THROW(SampleLayout(s, Scene(), seed));
    }
  }
}

TEST(Table1Test, CategoriesCoverThePapersPhenomena) {
  auto any = [](const std::vector<Scenario>& fs_, auto pred) {
    return std::count_if(fs_.begin(), fs_.end(), pred);
  };
  auto mentions = [](const Scenario& s, const std::string& word) {
    for (const auto& i : s.instructions) {
      if (i.find(word) != std::string::npos) return true;
    }
    return false;
  };
  for (Category c : kCategories) {
    SCOPED_TRACE(CategoryName(c));
    const auto& f = Families(c);
    EXPECT_GE(any(f, [&](const Scenario& s) { return mentions(s, "beside") || mentions(s, "next to") || mentions(s, "in front of"); }), 3);
    EXPECT_GE(any(f, [&](const Scenario& s) { return mentions(s, " it "); }), 10) << "anaphora";
    EXPECT_GE(any(f, [&](const Scenario& s) { return mentions(s, ", which "); }), 3) << "relative clauses";
  }
  EXPECT_GE(any(Families(Category::kSingleArm), [](const Scenario& s) { return !s.perturbations.empty(); }), 1);
  EXPECT_GE(any(Families(Category::kCrossArm), [](const Scenario& s) { return !s.perturbations.empty(); }), 1);
  EXPECT_GE(any(Families(Category::kLongHorizon), [](const Scenario& s) { return !s.perturbations.empty(); }), 1);
  // Operator preferences differ between families: both readings of "beside" occur.
  std::set<PredicateKind> beside;
  for (Category c : kCategories) {
    for (const Scenario& s : Families(c)) {
      if (s.instructions[0].find("beside") != std::string::npos || s.instructions[1].find("beside") != std::string::npos) {
        beside.insert(s.preferences.beside);
      }
    }
  }
  EXPECT_GE(beside.size(), 2u);
}

TEST(Table1Test, TrialIndexSelectsFamilyVariantAndLayoutDeterministically) {
  const auto& families = Families(Category::kSingleArm);
  const int n = static_cast<int>(families.size());
  std::map<std::pair<std::size_t, int>, int> seen;
  for (int i = 0; i < 5 * n; ++i) {
    const TrialSpec a = SelectTrial(families, i, 2026);
    const TrialSpec b = SelectTrial(families, i, 2026);
    EXPECT_EQ(a.family, b.family);
    EXPECT_EQ(a.variant, b.variant);
    EXPECT_EQ(a.layout_seed, b.layout_seed);
    EXPECT_EQ(a.instruction, b.instruction);
    EXPECT_EQ(a.family, static_cast<std::size_t>(i % n));
    EXPECT_EQ(a.variant, (i / n) % 5);
    EXPECT_EQ(a.instruction, families[a.family].instructions[static_cast<std::size_t>(a.variant)]);
    ++seen[{a.family, a.variant}];
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(5 * n)) << "every (family, variant) once in 5 x families trials";
  EXPECT_NE(SelectTrial(families, 3, 1).layout_seed, SelectTrial(families, 3, 2).layout_seed);
  EXPECT_NE(SelectTrial(families, 3, 1).layout_seed, SelectTrial(families, 3 + n, 1).layout_seed);
  EXPECT_THROW(SelectTrial({}, 0, 1), InputError);
  EXPECT_THROW(SelectTrial(families, -1, 1), InputError);
}

TEST(Table1Test, PreferencesParseAndReadTheAmbiguousWords) {
  const auto& families = Families(Category::kSingleArm);
  const auto it = std::find_if(families.begin(), families.end(), [](const Scenario& s) { return s.family == "red_next_to_blue"; });
  ASSERT_NE(it, families.end());
  EXPECT_EQ(it->preferences.Meaning("next to"), PredicateKind::kRightOf);
  EXPECT_NEAR(it->preferences.next_to_distance, 0.08, 1e-12);
  EXPECT_EQ(it->preferences.Meaning("behind"), PredicateKind::kBehind);
  EXPECT_FALSE(it->preferences.Meaning("over"));
  EXPECT_NE(it->preferences.Describe().find("next_to=right_of"), std::string::npos);
}

TEST(Table1BadInputTest, WrongVariantCount) {
  ExpectError("bad_variant_count.yaml", 4, {"instructions is a list of 3 variants", "exactly 5"});
}

TEST(Table1BadInputTest, ContradictoryGoals) {
  ExpectError("contradictory_directions.yaml", 12, {"right_of blue cube", "line 10", "left_of"});
  ExpectError("on_top_and_on_table.yaml", 5, {"on the table and on top of blue cube"});
  ExpectError("on_top_of_itself.yaml", 3, {"relates red cube to itself"});
  ExpectError("support_cycle.yaml", 3, {"support cycle"});
}

TEST(Table1BadInputTest, UnreachableGoal) {
  ExpectError("unreachable_goal.yaml", 3, {"no arm reaches", "green cube"});
}

TEST(Table1BadInputTest, UnknownObjectInAnInstruction) {
  ExpectError("unknown_instruction_object.yaml", 6, {"instructions[2]", "'yellow'", "names no object on the table"});
  ExpectError("absent_distractor.yaml", 7, {"instructions[3]", "'beer'"});
}

TEST(Table1BadInputTest, LongHorizonNeedsStepsAndPreferencesAreChecked) {
  ExpectError("long_horizon_without_steps.yaml", 1, {"long_horizon scenario has 0 steps"});
  ExpectError("bad_preference.yaml", 2, {"unknown meaning 'above'", "left_of"});
}

TEST(Table1BadInputTest, CategoryDirectoryMustMatch) {
  const fs::path dir = fs::temp_directory_path() / "kecra_table1_test" / "cross_arm";
  fs::create_directories(dir);
  fs::copy_file(CategoryDir(Category::kSingleArm) / "sa_01_red_on_blue.yaml", dir / "a.yaml",
                fs::copy_options::overwrite_existing);
  try {
    LoadCategory(dir, Scene());
    ADD_FAILURE() << "loaded a single_arm family from a cross_arm directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected category: cross_arm"), std::string::npos) << e.what();
  }
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace kecra::scenario

namespace kecra::scenario {
namespace {

// 200 drawn trial layouts per category: every one physically valid (cubes apart, each in an arm's
// reach, the family's object and reference on the sides its category needs), with the cubes'
// sides varying and distractors in view now and then.
TEST(Table1LayoutTest, TwoHundredDrawnLayoutsPerCategoryAreValidAndVaried) {
  const auto side = [](const Vec3& p) { return ReachingArm(p.x(), p.y()); };
  for (Category c : kCategories) {
    SCOPED_TRACE(CategoryName(c));
    const auto& families = Families(c);
    std::map<std::string, std::set<sim::ArmSide>> sides_seen;  // cube -> sides it was drawn on
    int with_distractor = 0;
    std::set<std::string> distinct;
    for (int index = 0; index < 200; ++index) {
      const TrialSpec trial = SelectTrial(families, index, 2025);
      const std::vector<Placement> layout = SampleLayout(*trial.scenario, Scene(), trial.layout_seed);
      EXPECT_EQ(LayoutProblem(*trial.scenario, Scene(), layout), std::nullopt) << trial.label;
      std::map<std::string, Vec3> at;
      std::string key;
      for (const Placement& p : layout) {
        at[p.object] = p.position;
        if (p.object.find("cube") != std::string::npos) {
          EXPECT_TRUE(side(p.position)) << trial.label << ": " << p.object << " out of reach";
          if (const auto s = side(p.position)) sides_seen[p.object].insert(*s);
          key += p.object + (side(p.position) == sim::ArmSide::kLeft ? "L" : "R");
        } else if (trial.scenario->layout.size() == 4) {
          ++with_distractor;  // a drawn distractor (the families that list them place them themselves)
        }
      }
      distinct.insert(key);
      for (std::size_t i = 0; i < layout.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          EXPECT_GE((layout[i].position - layout[j].position).head<2>().norm(), 0.09 - 1e-9) << trial.label;
        }
      }
      const std::vector<Predicate> relations = RequiredRelations(*trial.scenario);
      ASSERT_FALSE(relations.empty()) << trial.label;
      const Predicate& first = relations.front();
      const auto a = side(at[first.objects[0]]), b = side(at[first.reference]);
      if (c == Category::kSingleArm) {
        EXPECT_EQ(a, b) << trial.label;
      } else if (c == Category::kCrossArm) {
        EXPECT_NE(a, b) << trial.label;
      }
    }
    for (const auto& [cube, seen] : sides_seen) EXPECT_EQ(seen.size(), 2u) << cube << " was drawn on one side only";
    EXPECT_GE(distinct.size(), 4u) << "side assignments";
    EXPECT_GT(with_distractor, 10);
    EXPECT_LT(with_distractor, 150);
  }
}

TEST(Table1LayoutTest, DrawsAreDeterministicAndAFamilyThatCannotBeDrawnFailsToLoad) {
  const auto& families = Families(Category::kCrossArm);
  const TrialSpec trial = SelectTrial(families, 3, 7);
  const auto a = SampleLayout(*trial.scenario, Scene(), trial.layout_seed);
  const auto b = SampleLayout(*trial.scenario, Scene(), trial.layout_seed);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position, b[i].position);
  // Red on the blue cube with the two on opposite sides: a single-arm family cannot be drawn.
  ExpectError("undrawable_single_arm.yaml", 10, {"cannot be drawn", "needs two arms in a single_arm family"});
}

}  // namespace
}  // namespace kecra::scenario
