// Runs the counter graph on a checkpoint file and kills itself with SIGKILL in the middle of the
// episode (at the start of the step where the counter is `kill_at`), like a crashed benchmark worker.
// Usage: kecra_graph_crash_probe DB THREAD KILL_AT
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "test_graphs.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s DB THREAD KILL_AT\n", argv[0]);
    return 2;
  }
  const int kill_at = std::atoi(argv[3]);
  kecra::graph::testing::FakeWorld world;
  const kecra::graph::StateGraph graph =
      kecra::graph::testing::CounterGraph(&world, 5, [kill_at](const nlohmann::json& state) {
        if (state.value("counter", 0) == kill_at) kill(getpid(), SIGKILL);
      });
  kecra::graph::Checkpointer checkpointer(argv[1]);
  kecra::graph::Runner runner(graph, checkpointer, &world, 100);
  runner.Start(argv[2], nlohmann::json::object());
  std::fprintf(stderr, "the probe was not killed\n");
  return 3;
}
