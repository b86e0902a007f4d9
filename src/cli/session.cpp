#include "session.hpp"

#include <fstream>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/llm/openai_client.hpp"
#include "kecra/planner/reference_planner.hpp"

namespace kecra::cli {
namespace fs = std::filesystem;

void AddSessionOptions(CLI::App& command, SessionOptions& o) {
  command.add_option("scenario", o.scenario, "Scenario file, or a name under scenarios/")->capture_default_str();
  command.add_option("--seed", o.layout_seed, "Layout seed (randomised scenarios)")->capture_default_str();
  command.add_option("--mode", o.mode, "kecra, no-kg or prompt-only")->capture_default_str();
  command.add_option("--llm", o.llm, "reference (offline planner) or openai (any OpenAI-compatible server)")->capture_default_str();
  command.add_option("--model", o.model, "Chat model name for --llm openai (default gpt-4o)");
  command.add_option("--base-url", o.base_url, "OpenAI-compatible base URL (default $OPENAI_BASE_URL or OpenAI)");
  command.add_option("--cache", o.cache_path, "Record/replay cache file for LLM calls");
  command.add_option("--cache-mode", o.cache_mode, "off, read-write or replay")->capture_default_str();
  command.add_option("--llm-seed", o.llm_seed, "Seed of the reference planner / sent to the server")->capture_default_str();
  command.add_flag("--oracle", o.oracle, "Describe the scene from ground truth instead of perception (ablation)");
  command.add_option("--checkpoints", o.checkpoints, "Checkpoint database (SQLite)")->capture_default_str();
  command.add_option("--images", o.images, "Write the rendered scene at each checkpoint to this folder");
}

fs::path ResolveScenario(const std::string& argument) {
  if (fs::exists(argument)) return argument;
  const fs::path named = scenario::ScenarioPath(argument);
  if (fs::exists(named)) return named;
  throw InputError("scenario '" + argument + "' not found (neither a file nor " + named.string() + ")");
}

std::vector<motion::SlipEvent> SlipsOf(const scenario::Scenario& s, const sim::SceneModel& scene) {
  std::vector<motion::SlipEvent> slips;
  for (const scenario::Perturbation& p : s.perturbations) {
    motion::SlipEvent slip;
    slip.object = *scene.FindObject(p.object);
    slip.mode = p.mode == scenario::SlipMode::kLoosen ? motion::SlipEvent::Mode::kLoosen : motion::SlipEvent::Mode::kDisplace;
    if (p.during_pose) slip.during_pose = *p.during_pose - 1;
    slip.at_time = p.at_time;
    slip.opening = p.opening;
    slip.duration = p.duration;
    slip.offset = p.offset;
    slips.push_back(slip);
  }
  return slips;
}

namespace {

std::unique_ptr<llm::ChatModel> MakeBackend(const SessionOptions& o) {
  if (o.llm == "reference") return planner::MakeReferencePlanner(o.llm_seed);
  if (o.llm != "openai") throw InputError("unknown --llm '" + o.llm + "'; use reference or openai");
  llm::OpenAiConfig config = llm::OpenAiConfig::FromEnvironment();
  if (!o.base_url.empty()) config.base_url = o.base_url;
  config.RequireKey();
  return std::make_unique<llm::OpenAiChatModel>(config);
}

}  // namespace

std::unique_ptr<Session> OpenSession(const SessionOptions& o) {
  return OpenSession(o, scenario::LoadScenarioWithModel(ResolveScenario(o.scenario)), o.layout_seed);
}

std::unique_ptr<Session> OpenSession(const SessionOptions& o, scenario::LoadedScenario loaded, std::uint64_t layout_seed,
                                     const motion::ExecutorOptions& executor) {
  auto session = std::make_unique<Session>();
  const agent::AgentMode mode = agent::ParseAgentMode(o.mode);
  session->loaded = std::move(loaded);
  const sim::SceneModel& scene = *session->loaded.model;
  const scenario::Scenario& s = session->loaded.scenario;
  session->world = std::make_unique<sim::SceneState>(scene);
  const auto layout = scenario::SampleLayout(s, scene, layout_seed);
  scenario::ApplyLayout(layout, scene, *session->world);
  session->world->StepFor(0.3);
  for (const auto& placement : layout) {
    session->objects.push_back(scene.objects()[*scene.FindObject(placement.object)].display_name);
  }
  session->renderer = render::Renderer::Create(scene, {s.width, s.height});
  session->perceiver = perception::Perceiver::CreateDefault();

  std::unique_ptr<llm::ChatModel> backend = o.cache_mode == "replay" ? nullptr : MakeBackend(o);
  if (!o.cache_path.empty()) {
    session->cache = llm::ResponseCache::Open(o.cache_path);
    session->chat = std::make_unique<llm::CachingChatModel>(std::move(backend), session->cache.get(),
                                                            llm::ParseCacheMode(o.cache_mode));
  } else if (!backend) {
    throw InputError("--cache-mode replay needs --cache FILE");
  } else {
    session->chat = std::move(backend);
  }
  session->checkpoints = std::make_unique<graph::Checkpointer>(o.checkpoints);

  agent::AgentParts parts;
  parts.scene = &scene;
  parts.world = session->world.get();
  parts.renderer = session->renderer.get();
  parts.perceiver = session->perceiver.get();
  parts.chat = session->chat.get();
  parts.checkpoints = session->checkpoints.get();
  parts.goal = &s.goal;
  parts.slips = SlipsOf(s, scene);
  agent::AgentConfig config;
  config.mode = mode;
  config.model = o.llm == "openai" ? (o.model.empty() ? "gpt-4o" : o.model) : planner::kReferencePlannerModel;
  config.seed = static_cast<std::int64_t>(o.llm_seed);
  config.step_cap = s.step_cap;
  config.oracle_perception = o.oracle;
  config.queries = session->objects;
  config.image_dir = o.images;
  config.executor = executor;
  const fs::path demonstrations = AssetPath("prompts/demonstrations.txt");
  if (fs::exists(demonstrations)) {
    std::ifstream file(demonstrations);
    config.demonstrations.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  session->agent = std::make_unique<agent::KecraAgent>(std::move(parts), config, agent::PromptLibrary::LoadDefault());
  return session;
}

}  // namespace kecra::cli
