// Learning, measured (issue: long-term memory): one stream of trials of the Table 1 families whose
// instructions use an ambiguous word with a hidden reading ("beside", "next to", "near"), run in
// order in kecra (one fresh knowledge graph for the stream) and in no-kg. Each family appears
// once per round, on another instruction variant and layout (variants rotate so that every round
// mixes them alike). Prints both step curves, the
// means per round, and checks that a kecra trial whose retrievals found nothing is identical to
// its no-kg twin (the modes differ only where retrieval changed a prompt).
// Usage: learning_bench [rounds (default 3)] [suite seed (default 2025)] [k] [floor] (retrieval; default: the memory's)
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <regex>

#include "bench_context.hpp"
#include "kecra/core/stable_hash.hpp"
#include "kecra/harness/trial.hpp"
#include "kecra/memory/episode_memory.hpp"
#include "kecra/scenario/table1.hpp"

namespace kecra::bench {
namespace {

struct StreamTrial {
  const std::vector<scenario::Scenario>* category = nullptr;
  int index = 0;  // trial index in its category
};

// The families whose description uses an ambiguous relation word.
bool Ambiguous(const scenario::Scenario& s) {
  static const std::regex words("\\b(beside|next to|near)\\b", std::regex::icase);
  return std::regex_search(s.description, words);
}

// Runs the stream in `mode`; kecra gets a fresh in-memory graph.
std::vector<harness::TrialResult> RunStream(const std::vector<StreamTrial>& stream, agent::AgentMode mode, std::uint64_t suite_seed,
                                           const memory::MemorySettings& settings) {
  harness::Workbench bench(sim::SceneModel::LoadDefault(), harness::ChatBackend::Open({}), ":memory:");
  std::unique_ptr<memory::EpisodeMemory> memory;
  harness::CellOptions cell;
  cell.mode = mode;
  if (mode == agent::AgentMode::kKecra) {
    memory = memory::OpenMemory(settings, bench.chat().embedder());
    cell.memory = memory.get();
  }
  std::vector<harness::TrialResult> results;
  for (const StreamTrial& t : stream) {
    harness::TrialRequest request;
    request.spec = scenario::SelectTrial(*t.category, t.index, suite_seed);
    request.operator_seed = SeedFor(suite_seed, request.spec.label);
    results.push_back(harness::RunTrial(bench, request, cell));
  }
  return results;
}

int Hits(const harness::TrialResult& r) {
  int n = 0;
  for (const auto& retrieval : r.retrievals) n += static_cast<int>(retrieval.hits.size());
  return n;
}

// The same trial, step for step: status, steps, fixes and every line of the dialogue.
bool Identical(const harness::TrialResult& a, const harness::TrialResult& b) {
  if (a.status != b.status || a.steps != b.steps || a.fixes != b.fixes || a.dialogue.size() != b.dialogue.size()) return false;
  for (std::size_t i = 0; i < a.dialogue.size(); ++i) {
    if (a.dialogue[i].speaker != b.dialogue[i].speaker || a.dialogue[i].text != b.dialogue[i].text) return false;
  }
  return true;
}

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string current;
  for (char c : text) {
    if (c == separator) {
      if (!current.empty()) out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) out.push_back(current);
  return out;
}

}  // namespace
}  // namespace kecra::bench

int main(int argc, char** argv) {
  using namespace kecra;
  using namespace kecra::bench;
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::uint64_t suite_seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 2025;
  memory::MemorySettings settings;
  if (argc > 3) settings.retrieval.k = std::atoi(argv[3]);
  if (argc > 4) settings.retrieval.floor = std::atof(argv[4]);
  PrintContext("learning_bench");
  auto model = sim::SceneModel::LoadDefault();
  std::vector<std::vector<scenario::Scenario>> categories;
  for (scenario::Category c : {scenario::Category::kSingleArm, scenario::Category::kCrossArm, scenario::Category::kLongHorizon}) {
    categories.push_back(scenario::LoadCategory(scenario::CategoryDir(c), *model));
  }
  // Round r runs family number j (of the ambiguous ones) on variant (j + r) mod 5, with the
  // layout of that trial index: each round mixes the variants alike, so the rounds are equally
  // hard and a curve that falls shows what was learned, not easier wordings.
  std::vector<StreamTrial> stream;
  for (int round = 0; round < rounds; ++round) {
    int j = 0;
    for (const auto& families : categories) {
      const int count = static_cast<int>(families.size());
      for (int f = 0; f < count; ++f) {
        if (!Ambiguous(families[static_cast<std::size_t>(f)])) continue;
        const int variant = (j++ + round) % scenario::kVariantsPerFamily;
        stream.push_back({&families, f + count * (variant + scenario::kVariantsPerFamily * (round / scenario::kVariantsPerFamily))});
      }
    }
  }
  const std::size_t per_round = stream.size() / static_cast<std::size_t>(rounds);
  std::cout << "# stream: " << stream.size() << " trials (" << per_round << " families x " << rounds << " rounds), suite seed "
            << suite_seed << ", reference planner, rendered perception, retrieval k " << settings.retrieval.k << " floor "
            << settings.retrieval.floor << " maturity " << settings.retrieval.max_corrections << "\n";
  std::vector<harness::TrialResult> no_kg, kecra;
  const double no_kg_s = Seconds([&] { no_kg = RunStream(stream, agent::AgentMode::kNoKg, suite_seed, settings); });
  const double kecra_s = Seconds([&] { kecra = RunStream(stream, agent::AgentMode::kKecra, suite_seed, settings); });
  std::cout << "trial\tround\tlabel\tno-kg steps\tno-kg status\tkecra steps\tkecra status\tkecra hits\tidentical\n";
  int without_hits = 0, without_hits_identical = 0;
  std::vector<std::vector<double>> steps_no_kg(static_cast<std::size_t>(rounds)), steps_kecra(static_cast<std::size_t>(rounds));
  std::vector<int> success_no_kg(static_cast<std::size_t>(rounds)), success_kecra(static_cast<std::size_t>(rounds));
  for (std::size_t i = 0; i < stream.size(); ++i) {
    const auto& a = no_kg[i];
    const auto& b = kecra[i];
    const std::size_t round = i / per_round;
    const bool same = Identical(a, b);
    if (Hits(b) == 0) {
      ++without_hits;
      without_hits_identical += same ? 1 : 0;
    }
    steps_no_kg[round].push_back(a.steps);
    steps_kecra[round].push_back(b.steps);
    success_no_kg[round] += a.status == harness::TrialStatus::kSuccess;
    success_kecra[round] += b.status == harness::TrialStatus::kSuccess;
    std::cout << i << "\t" << round << "\t" << a.label << "\t" << a.steps << "\t" << harness::TrialStatusName(a.status) << "\t"
              << b.steps << "\t" << harness::TrialStatusName(b.status) << "\t" << Hits(b) << "\t" << (same ? "yes" : "no") << "\n";
  }
  std::cout << std::fixed << std::setprecision(2) << "\nround\tno-kg mean steps\tkecra mean steps\tno-kg success\tkecra success\n";
  std::vector<double> all_a, all_b;
  for (std::size_t r = 0; r < static_cast<std::size_t>(rounds); ++r) {
    std::cout << r << "\t" << Mean(steps_no_kg[r]) << "\t" << Mean(steps_kecra[r]) << "\t" << success_no_kg[r] << "/" << per_round << "\t"
              << success_kecra[r] << "/" << per_round << "\n";
    all_a.insert(all_a.end(), steps_no_kg[r].begin(), steps_no_kg[r].end());
    all_b.insert(all_b.end(), steps_kecra[r].begin(), steps_kecra[r].end());
  }
  std::cout << "all\t" << Mean(all_a) << "\t" << Mean(all_b) << "\n";
  // KECRA_SHOW_TRIAL=3,17: those trials' dialogues and retrievals, for a closer look.
  for (const std::string& item : Split(std::getenv("KECRA_SHOW_TRIAL") ? std::getenv("KECRA_SHOW_TRIAL") : "", ',')) {
    const std::size_t i = static_cast<std::size_t>(std::atoi(item.c_str()));
    if (i >= stream.size()) continue;
    for (const auto* r : {&no_kg.at(i), &kecra.at(i)}) {
      std::cout << "\n== " << r->mode << " " << r->label << "\n";
      for (const auto& turn : r->dialogue) std::cout << turn.speaker << ": " << turn.text << "\n";
      for (const auto& retrieval : r->retrievals) std::cout << "-- retrieval for \"" << retrieval.query << "\":\n" << retrieval.examples << "\n";
    }
  }
  std::cout << "kecra trials whose retrievals found nothing: " << without_hits << ", identical to no-kg: " << without_hits_identical << "\n";
  std::cout << "wall time: no-kg " << no_kg_s << " s, kecra " << kecra_s << " s\n";
  return without_hits == without_hits_identical ? 0 : 1;
}
