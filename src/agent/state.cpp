#include "kecra/agent/state.hpp"

#include "kecra/core/error.hpp"
#include "kecra/core/json_numbers.hpp"

namespace kecra::agent {
namespace {

using nlohmann::json;

// An enum from its name in `table`; throws InputError naming the field and the choices.
template <typename Enum, std::size_t N>
Enum EnumFrom(const json& j, const char* field, const EnumName<Enum> (&table)[N]) {
  const std::string name = j.at(field).get<std::string>();
  if (const auto value = ValueOf(table, name)) return *value;
  throw InputError(std::string("\"") + field + "\" is '" + name + "'; expected " + NameList(table));
}

}  // namespace

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(NodeVisit, node, steps, outcome)
void to_json(json& j, const LlmCall& c) {
  j = {{"node", c.node},
       {"messages", c.messages},
       {"answer", c.answer},
       {"finish_reason", c.finish_reason},
       {"prompt_tokens", c.prompt_tokens},
       {"completion_tokens", c.completion_tokens},
       {"latency_s", c.latency_s},
       {"from_cache", c.from_cache},
       {"attempts", c.attempts},
       {"faults", c.faults}};
  if (c.error) {
    j["error"] = llm::LlmErrorKindName(*c.error);
    j["error_message"] = c.error_message;
  }
}
// Records written before faults were recorded (results schema 1) have no attempts, faults or error.
void from_json(const json& j, LlmCall& c) {
  c.node = j.at("node").get<std::string>();
  c.messages = j.at("messages").get<std::vector<llm::ChatMessage>>();
  c.answer = j.at("answer").get<std::string>();
  c.finish_reason = j.at("finish_reason").get<std::string>();
  c.prompt_tokens = j.at("prompt_tokens").get<std::int64_t>();
  c.completion_tokens = j.at("completion_tokens").get<std::int64_t>();
  c.latency_s = j.at("latency_s").get<double>();
  c.from_cache = j.at("from_cache").get<bool>();
  c.attempts = j.value("attempts", 1);
  c.faults = j.contains("faults") ? j.at("faults").get<std::vector<llm::LlmFault>>() : std::vector<llm::LlmFault>{};
  c.error.reset();
  c.error_message.clear();
  if (j.contains("error")) {
    c.error = EnumFrom(j, "error", llm::kLlmErrorKindNames);
    c.error_message = j.at("error_message").get<std::string>();
  }
}
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AnswerRecord, node, approved, correction, ignored)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RetrievalHit, key, text, similarity)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PoseFixEvent, pose_round, problems)

void to_json(json& j, const ExecutionRecord& e) { j = {{"poses", e.poses}, {"report", e.report}}; }
void from_json(const json& j, ExecutionRecord& e) {
  e.poses = j.at("poses").get<std::vector<vocab::Pose>>();
  e.report = j.at("report").get<motion::ExecutionReport>();
}

void to_json(json& j, const RetrievalRecord& r) {
  j = {{"point", NameOf(kRetrievalPointNames, r.point)}, {"query", r.query}, {"examples", r.examples}, {"hits", r.hits}};
}
void from_json(const json& j, RetrievalRecord& r) {
  r.point = EnumFrom(j, "point", kRetrievalPointNames);
  r.query = j.at("query").get<std::string>();
  r.examples = j.at("examples").get<std::string>();
  r.hits = j.at("hits").get<std::vector<RetrievalHit>>();
}

void to_json(json& j, const AgentState& s) {
  j = {{"state_version", kAgentStateVersion},
       {"mode", AgentModeName(s.mode)},
       {"instruction", s.instruction},
       {"environment", s.environment},
       {"environments", s.environments},
       {"tasks", s.tasks},
       {"task_lists", s.task_lists},
       {"poses", s.poses},
       {"task_feedback", s.task_feedback},
       {"pose_feedback", s.pose_feedback},
       {"task_examples", s.task_examples},
       {"pose_examples", s.pose_examples},
       {"pose_conversation", s.pose_conversation},
       {"pose_issues", s.pose_issues},
       {"executions", s.executions},
       {"steps", s.steps},
       {"fixes", s.fixes},
       {"fixes_this_round", s.fixes_this_round},
       {"task_reasks", s.task_reasks},
       {"task_round", s.task_round},
       {"pose_round", s.pose_round},
       {"detail", s.detail},
       {"visits", s.visits},
       {"llm_calls", s.llm_calls},
       {"answers", s.answers},
       {"validation_errors", s.validation_errors},
       {"retrievals", s.retrievals},
       {"pose_fix_events", s.pose_fix_events}};
  j["task_reask"] = s.task_reask ? json{{"answer", s.task_reask->answer}, {"errors", s.task_reask->errors}} : json(nullptr);
  j["status"] = s.status ? json(EpisodeStatusName(*s.status)) : json(nullptr);
  if (s.llm_error) j["llm_error"] = llm::LlmErrorKindName(*s.llm_error);
}

void from_json(const json& j, AgentState& s) {
  if (!j.is_object()) throw Error(std::string("the agent state cannot be read: it is ") + j.type_name() + ", not an object");
  RequireRecordNumbers(j, "the agent state");
  const int version = j.contains("state_version") && j["state_version"].is_number_integer() ? j["state_version"].get<int>() : 1;
  if (version != kAgentStateVersion) {
    throw Error("the agent state has layout version " + std::to_string(version) + "; this kecra reads version " +
                std::to_string(kAgentStateVersion) + " (the thread was written by another version: start a new thread)");
  }
  try {
    s.mode = EnumFrom(j, "mode", kAgentModeNames);
    s.instruction = j.at("instruction").get<std::string>();
    s.environment = j.at("environment").get<std::string>();
    s.environments = j.at("environments").get<std::vector<std::string>>();
    s.tasks = j.at("tasks").get<std::vector<vocab::SubTask>>();
    s.task_lists = j.at("task_lists").get<std::vector<std::vector<vocab::SubTask>>>();
    s.poses = j.at("poses").get<std::vector<vocab::Pose>>();
    s.task_feedback = j.at("task_feedback").get<std::vector<std::string>>();
    s.pose_feedback = j.at("pose_feedback").get<std::vector<std::string>>();
    s.task_examples = j.at("task_examples").get<std::vector<std::string>>();
    s.pose_examples = j.at("pose_examples").get<std::vector<std::string>>();
    s.task_reask.reset();
    if (!j.at("task_reask").is_null()) {
      s.task_reask = TaskReask{j["task_reask"].at("answer").get<std::string>(),
                               j["task_reask"].at("errors").get<std::vector<std::string>>()};
    }
    s.pose_conversation = j.at("pose_conversation").get<std::vector<llm::ChatMessage>>();
    s.pose_issues = j.at("pose_issues").get<std::vector<vocab::PoseIssue>>();
    s.executions = j.at("executions").get<std::vector<ExecutionRecord>>();
    s.steps = j.at("steps").get<int>();
    s.fixes = j.at("fixes").get<int>();
    s.fixes_this_round = j.at("fixes_this_round").get<int>();
    s.task_reasks = j.at("task_reasks").get<int>();
    s.task_round = j.at("task_round").get<int>();
    s.pose_round = j.at("pose_round").get<int>();
    s.status.reset();
    if (!j.at("status").is_null()) s.status = EnumFrom(j, "status", kEpisodeStatusNames);
    s.detail = j.at("detail").get<std::string>();
    s.llm_error.reset();  // absent in states written before it was recorded
    if (j.contains("llm_error")) s.llm_error = EnumFrom(j, "llm_error", llm::kLlmErrorKindNames);
    s.visits = j.at("visits").get<std::vector<NodeVisit>>();
    s.llm_calls = j.at("llm_calls").get<std::vector<LlmCall>>();
    s.answers = j.at("answers").get<std::vector<AnswerRecord>>();
    s.validation_errors = j.at("validation_errors").get<std::vector<std::string>>();
    s.retrievals = j.at("retrievals").get<std::vector<RetrievalRecord>>();
    s.pose_fix_events = j.at("pose_fix_events").get<std::vector<PoseFixEvent>>();
  } catch (const json::exception& e) {
    throw Error(std::string("the agent state cannot be read: ") + e.what());
  }
}

}  // namespace kecra::agent
