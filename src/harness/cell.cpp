#include "kecra/harness/cell.hpp"

#include <fstream>
#include <iterator>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/perception/metrics.hpp"
#include "kecra/scenario/predicates.hpp"

namespace kecra::harness {
namespace fs = std::filesystem;

// Simulated seconds a drawn layout settles before anything looks at it.
constexpr double kSettleLayout = 0.3;

std::vector<motion::SlipEvent> SlipsOf(const scenario::Scenario& s, const sim::SceneModel& scene) {
  std::vector<motion::SlipEvent> slips;
  for (const scenario::Perturbation& p : s.perturbations) {
    const auto object = scene.FindObject(p.object);
    if (!object) throw InputError(s.path.string() + ":" + std::to_string(p.line) + ": slip of unknown object '" + p.object + "'");
    motion::SlipEvent slip;
    slip.object = *object;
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

// ---------------------------------------------------------------- Workbench

Workbench::Workbench(std::unique_ptr<sim::SceneModel> scene, std::unique_ptr<ChatBackend> chat,
                     const fs::path& checkpoints)
    : scene_(std::move(scene)),
      chat_(std::move(chat)),
      checkpoints_(std::make_unique<graph::Checkpointer>(checkpoints)),
      perceiver_(perception::Perceiver::CreateDefault()),
      prompts_(agent::PromptLibrary::LoadDefault()) {
  if (!scene_ || !chat_) throw InputError("a workbench needs a scene model and a chat backend");
}

void Workbench::UseChat(std::unique_ptr<ChatBackend> chat) {
  if (!chat) throw InputError("a workbench needs a chat backend");
  chat_ = std::move(chat);
}

void Workbench::UseCheckpoints(const fs::path& checkpoints) { checkpoints_ = std::make_unique<graph::Checkpointer>(checkpoints); }

Workbench::~Workbench() = default;

render::Renderer& Workbench::RendererFor(int width, int height) {
  auto& renderer = renderers_[{width, height}];
  if (!renderer) renderer = render::Renderer::Create(*scene_, {width, height});
  return *renderer;
}

// ---------------------------------------------------------------- Cell

Cell::Cell(Workbench& bench, const scenario::Scenario& s, std::uint64_t layout_seed, const CellOptions& options)
    : bench_(bench), scenario_(s), oracle_perception_(options.oracle_perception), steps_(s, bench.scene()) {
  const sim::SceneModel& scene = bench.scene();
  world_ = std::make_unique<sim::SceneState>(scene);
  const auto layout = scenario::SampleLayout(s, scene, layout_seed);
  scenario::ApplyLayout(layout, scene, *world_);
  world_->StepFor(kSettleLayout);
  for (const auto& placement : layout) objects_.push_back(scene.objects()[*scene.FindObject(placement.object)].display_name);

  agent::AgentParts parts;
  parts.scene = &scene;
  parts.world = world_.get();
  parts.renderer = &bench.RendererFor(s.width, s.height);
  parts.perceiver = &bench.perceiver();
  parts.chat = &bench.chat().model();
  parts.checkpoints = &bench.checkpoints();
  parts.memory = options.memory;
  parts.slips = SlipsOf(s, scene);
  agent::AgentConfig config;
  config.mode = options.mode;
  config.model = bench.chat().model_name();
  config.seed = static_cast<std::int64_t>(bench.chat().seed());
  config.step_cap = s.step_cap;
  config.oracle_perception = options.oracle_perception;
  config.queries = objects_;
  config.image_dir = options.image_dir;
  config.executor = options.executor;
  config.executor.on_frame = [this, also = options.executor.on_frame](const sim::SceneState& state) {
    steps_.Observe(state);
    if (also) also(state);
  };
  config.demonstrations = options.demonstrations;
  agent_ = std::make_unique<agent::KecraAgent>(std::move(parts), config, bench.prompts());
}

Cell::~Cell() = default;

std::vector<GoalVerdict> Cell::Judge() {
  steps_.Observe(*world_);
  std::vector<GoalVerdict> verdicts = steps_.Verdicts();
  const scenario::GoalResult goal = scenario::EvaluateGoal(scenario_.goal, bench_.scene(), *world_);
  for (std::size_t i = 0; i < scenario_.goal.size(); ++i) {
    verdicts.push_back({scenario_.goal[i].Describe(), goal.results[i].holds, goal.results[i].reason});
  }
  return verdicts;
}

PerceptionCheck Cell::CheckPerception() const {
  render::Renderer& renderer = bench_.RendererFor(scenario_.width, scenario_.height);
  const render::Frame frame = renderer.Render(*world_, render::Channels{true, true, true});
  const perception::PerceptionResult seen = oracle_perception_ ? perception::PerceiveOracle(*world_, objects_)
                                                               : bench_.perceiver().Perceive(frame, objects_);
  const perception::PerceptionMetrics metrics = perception::EvaluatePerception(*world_, seen, frame.labels);
  PerceptionCheck check;
  check.true_positives = metrics.true_positives;
  check.false_positives = metrics.false_positives;
  check.false_negatives = metrics.false_negatives;
  check.mean_position_error_m = metrics.mean_position_error_m;
  check.max_position_error_m = metrics.max_position_error_m;
  for (const auto& object : metrics.objects) {
    check.objects.push_back({object.query, object.detected, object.correct, object.position_error_m});
  }
  return check;
}

bool GoalHolds(const std::vector<GoalVerdict>& verdicts) {
  for (const auto& verdict : verdicts) {
    if (!verdict.holds) return false;
  }
  return true;
}

}  // namespace kecra::harness
