// report.html of an impact run, made from its RunResult (report.h draws it).
#pragma once

#include "scenarios/report.h"
#include "scenarios/result.h"

namespace ped::scenarios {

/// The page: headline facts, landmark trajectories, head acceleration with the HIC15 window, section forces and
/// moments, zone forces, the struck knee, the energy audit and the kinematic snapshots.
Report run_report(const RunResult& r);

}  // namespace ped::scenarios
