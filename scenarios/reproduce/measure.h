// Our side of the comparison: every quantity paper_items.h can name, measured from the reproduction's runs as a flat
// JSON object (key -> number | text | null when the run did not give it). Units are in the keys (`_ms`, `_pct`,
// `_kPa`, `_N`, `_g`, `_deg`, `_mm`); everything else is dimensionless.
//
//   rig.stress_strain.<model>.    nrmse_mean_pct (mean over the rates that ended normally), nrmse_at_<rate>_pct,
//                                 stress_end_mean_kPa (at the end strain), layer_stretch_ratio_max (over the rates),
//                                 rest_force_vs_ehtm_pct / _abs_pct (settled force vs the EHTM alone, first rate)
//   rig.force_length.<model>.     deviation_max_from_rest (|f_norm - F_isom| at belly lengths >= 1), deviation_rms,
//                                 rest_vs_ehtm_pct
//   swing.<model>.                status, time_to_177_ms, knee_max_deg, hip_max_deg, peak_time_ms, peak_reached,
//                                 knee_at_peak_deg, hip_at_peak_deg, energy_error_pct, j_min
//   impact.<model>.               status, hic15, hic15_warning, head_peak_g, head_impact_time_ms (after first contact),
//                                 head_impact_zone, femur_force_peak_N, tibia_force_peak_N, bone_strain_max_pct,
//                                 energy_error_pct, j_min, patella_displacement_max_mm,
//                                 patellar_ligament_strain_max_pct, head_path_rms_to_passive_mm (1d, hybrid)
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "scenarios/reproduce/reproduce.h"

namespace ped::reproduce {

nlohmann::json measure(const PaperRuns& runs);

/// RMS distance between two x-z paths sampled at times t_a, t_b (each from its own run's start t_a[0], t_b[0]) over
/// the common time since the start up to `until_s` (since the start) [m]; NaN without common samples. The second
/// path is interpolated linearly at the first's times.
double path_rms_distance(const std::vector<double>& t_a, const std::vector<double>& x_a, const std::vector<double>& z_a,
                         const std::vector<double>& t_b, const std::vector<double>& x_b, const std::vector<double>& z_b,
                         double until_s);

}  // namespace ped::reproduce
