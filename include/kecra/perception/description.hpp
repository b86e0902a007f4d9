// The environment description the agent reads (paper, Figure 2): one sentence per object with its
// name, size and position in each arm's base frame; fixed decimals, deterministic.
#pragma once

#include <string>

#include "kecra/perception/pipeline.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::perception {

// The description: a first line naming the mode ("Environment (perception: rendered RGB-D):"),
// then one line per found object, e.g.
// "- The red cube is 0.050 m x 0.050 m x 0.050 m (length x width x height); its centre is at
//  (0.500, 0.025, 0.010) m in the right arm's base frame and (0.500, -0.975, 0.010) m in the left
//  arm's base frame."
// then one line per query not found. Positions to the millimetre.
std::string DescribeEnvironment(const sim::SceneModel& scene, const PerceptionResult& result);

}  // namespace kecra::perception
