#include "kecra/harness/trial_result.hpp"

#include "kecra/core/error.hpp"
#include "kecra/core/json_numbers.hpp"

namespace kecra::harness {

using nlohmann::json;

const char* TrialStatusName(TrialStatus status) { return NameOf(kTrialStatusNames, status); }

std::optional<TrialStatus> ParseTrialStatus(const std::string& name) { return ValueOf(kTrialStatusNames, name); }

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GoalVerdict, predicate, holds, reason)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ObjectCheck, query, detected, correct, position_error_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PerceptionCheck, true_positives, false_positives, false_negatives, mean_position_error_m,
                                   max_position_error_m, objects)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DialogueTurn, speaker, text)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrialTimings, total_s, llm_s, execution_wall_s, sim_s, physics_s, rendering_s, perception_s,
                                   planner_s, memory_s, database_s)

void to_json(json& j, const TrialResult& r) {
  j = {{"label", r.label},
       {"thread_id", r.thread_id},
       {"scenario", r.scenario},
       {"category", r.category},
       {"trial_index", r.trial_index},
       {"variant", r.variant},
       {"layout_seed", r.layout_seed},
       {"instruction", r.instruction},
       {"mode", r.mode},
       {"model", r.model},
       {"operator", r.operator_description},
       {"against_convention", r.against_convention},
       {"status", TrialStatusName(r.status)},
       {"detail", r.detail},
       {"episode_status", r.episode_status},
       {"steps", r.steps},
       {"fixes", r.fixes},
       {"llm_calls", r.llm_calls},
       {"prompt_tokens", r.prompt_tokens},
       {"completion_tokens", r.completion_tokens},
       {"timings", r.timings},
       {"verdicts", r.verdicts},
       {"perception", r.perception},
       {"dialogue", r.dialogue},
       {"retrievals", r.retrievals},
       {"episode", r.episode ? json(*r.episode) : json(nullptr)}};
}

void from_json(const json& j, TrialResult& r) {
  RequireRecordNumbers(j, "the trial record");
  try {
    r.label = j.at("label").get<std::string>();
    r.thread_id = j.at("thread_id").get<std::string>();
    r.scenario = j.at("scenario").get<std::string>();
    r.category = j.at("category").get<std::string>();
    r.trial_index = j.at("trial_index").get<int>();
    r.variant = j.at("variant").get<int>();
    r.layout_seed = j.at("layout_seed").get<std::uint64_t>();
    r.instruction = j.at("instruction").get<std::string>();
    r.mode = j.at("mode").get<std::string>();
    r.model = j.at("model").get<std::string>();
    r.operator_description = j.at("operator").get<std::string>();
    r.against_convention = j.at("against_convention").get<bool>();
    const std::string status = j.at("status").get<std::string>();
    const auto parsed = ParseTrialStatus(status);
    if (!parsed) throw InputError("\"status\" is '" + status + "'; expected " + NameList(kTrialStatusNames));
    r.status = *parsed;
    r.detail = j.at("detail").get<std::string>();
    r.episode_status = j.at("episode_status").get<std::string>();
    r.steps = j.at("steps").get<int>();
    r.fixes = j.at("fixes").get<int>();
    r.llm_calls = j.at("llm_calls").get<int>();
    r.prompt_tokens = j.at("prompt_tokens").get<std::int64_t>();
    r.completion_tokens = j.at("completion_tokens").get<std::int64_t>();
    r.timings = j.at("timings").get<TrialTimings>();
    r.verdicts = j.at("verdicts").get<std::vector<GoalVerdict>>();
    r.perception = j.at("perception").get<PerceptionCheck>();
    r.dialogue = j.at("dialogue").get<std::vector<DialogueTurn>>();
    r.retrievals = j.at("retrievals").get<std::vector<agent::RetrievalRecord>>();
    r.episode.reset();
    if (const auto it = j.find("episode"); it != j.end() && !it->is_null()) r.episode = it->get<agent::AgentState>();
  } catch (const json::exception& e) {
    throw Error(std::string("not a trial record: ") + e.what());
  }
}

}  // namespace kecra::harness
