#include "kecra/motion/grasp.hpp"

namespace kecra::motion {

int PadsTouching(const sim::SceneState& state, sim::ArmSide arm, int object) {
  const mjData* d = state.mj();
  const sim::ArmInfo& info = state.model().arm(arm);
  const int object_geom = state.model().objects().at(object).geom;
  bool touching[2] = {false, false};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    for (int pad = 0; pad < 2; ++pad) {
      const int g = info.pad_geoms[pad];
      if ((contact.geom1 == g && contact.geom2 == object_geom) ||
          (contact.geom2 == g && contact.geom1 == object_geom)) {
        touching[pad] = true;
      }
    }
  }
  return static_cast<int>(touching[0]) + static_cast<int>(touching[1]);
}

std::optional<int> GraspedObject(const sim::SceneState& state, sim::ArmSide arm) {
  const int count = static_cast<int>(state.model().objects().size());
  for (int object = 0; object < count; ++object) {
    if (PadsTouching(state, arm, object) == 2) return object;
  }
  return std::nullopt;
}

}  // namespace kecra::motion
