// Shared fixtures of the soft-muscle tests that need the shipped data: the muscle library, the AM50 body model and
// its segment poses in the reference configuration (each loaded once per test program).
#pragma once

#include <vector>

#include "bodies/load.h"
#include "bodies/model.h"
#include "bodies/soft/muscle_set.h"

namespace ped::test {

inline const ped::bodies::soft::MuscleLibrary& muscle_library() {
  static const ped::bodies::soft::MuscleLibrary l = ped::bodies::soft::load_muscle_library();
  return l;
}
inline const ped::bodies::BodyModel& am50_model() {
  static const ped::bodies::BodyModel m = ped::bodies::load_body_model(PED_DATA_DIR "/bodies/am50");
  return m;
}
/// The segment poses of the model's reference configuration (body-model convention).
inline std::vector<ped::bodies::Pose> reference_segment_poses(const ped::bodies::BodyModel& m) {
  std::vector<ped::bodies::Pose> p;
  for (const auto& g : m.segments) p.push_back(g.reference);
  return p;
}

}  // namespace ped::test
