#include "scenarios/reproduce/measure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/output.h"

namespace ped::reproduce {

namespace {

using nlohmann::json;
using scenarios::RunResult;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json num(double v) { return std::isfinite(v) ? json(v) : json(); }
json num(const std::optional<double>& v, double scale = 1.0) { return v ? num(*v * scale) : json(); }

void measure_stress_strain(const std::string& model, const bodies::soft::rig::SoftRigResult& r, json& m) {
  const std::string k = "rig.stress_strain." + model + ".";
  double nrmse_sum = 0.0, stress_sum = 0.0, ratio_max = kNaN;
  int nrmse_n = 0, stress_n = 0;
  for (const auto& run : r.runs) {
    const bool ok = run.status == output::kNormal;
    m[k + fmt::format("nrmse_at_{:g}_per_s_pct", run.rate)] = ok ? num(100.0 * run.nrmse) : json();
    if (!ok) continue;
    if (std::isfinite(run.nrmse)) nrmse_sum += run.nrmse, ++nrmse_n;
    if (std::isfinite(run.stress_end)) stress_sum += run.stress_end, ++stress_n;
    ratio_max = std::isfinite(ratio_max) ? std::max(ratio_max, run.layer_stretch_ratio) : run.layer_stretch_ratio;
  }
  m[k + "nrmse_mean_pct"] = nrmse_n ? json(100.0 * nrmse_sum / nrmse_n) : json();
  m[k + "stress_end_mean_kPa"] = stress_n ? json(1e-3 * stress_sum / stress_n) : json();
  m[k + "layer_stretch_ratio_max"] = num(ratio_max);
  const bool settled = !r.runs.empty() && r.runs.front().force_ehtm_alone > 0.0 && r.runs.front().force_settled > 0.0;
  const double rest = settled ? 100.0 * (r.runs.front().force_settled / r.runs.front().force_ehtm_alone - 1.0) : kNaN;
  m[k + "rest_force_vs_ehtm_pct"] = num(rest);
  m[k + "rest_force_vs_ehtm_abs_pct"] = num(std::abs(rest));
}

void measure_force_length(const std::string& model, const bodies::soft::rig::SoftRigResult& r, json& m) {
  const std::string k = "rig.force_length." + model + ".";
  double dev = kNaN;
  for (const auto& p : r.points)
    if (p.status == output::kNormal && p.x_target >= 1.0 - 1e-9) {
      const double d = std::abs(p.f_norm - p.f_isom);
      dev = std::isfinite(dev) ? std::max(dev, d) : d;
    }
  m[k + "deviation_max_from_rest"] = num(dev);
  m[k + "deviation_rms"] = num(r.deviation_rms);
  m[k + "rest_vs_ehtm_pct"] = r.force_rest_ehtm > 0.0 ? num(100.0 * (r.force_rest / r.force_rest_ehtm - 1.0)) : json();
}

/// What every body run gives: status, energy, J_min.
void measure_run(const std::string& k, const scenarios::CompareRun& run, json& m) {
  m[k + "status"] = run.result ? run.result->status : std::string(output::kError);
  if (!run.result) return;
  const RunResult& r = *run.result;
  m[k + "energy_error_pct"] = num(100.0 * r.energy.error_max);
  m[k + "j_min"] = r.soft ? num(r.soft->min_volume_ratio) : json();
}

void measure_swing(const std::string& model, const scenarios::CompareRun& run, json& m) {
  const std::string k = "swing." + model + ".";
  measure_run(k, run, m);
  if (!run.result || !run.result->swing) return;
  const auto& s = *run.result->swing;
  m[k + "time_to_177_ms"] = num(s.time_to_177_s, 1e3);
  m[k + "knee_max_deg"] = s.knee_included_max_deg;
  m[k + "hip_max_deg"] = s.hip_included_max_deg;
  m[k + "peak_time_ms"] = 1e3 * s.peak_time_s;
  m[k + "peak_reached"] = s.peak_reached;
  m[k + "knee_at_peak_deg"] = s.knee_at_peak_deg;
  m[k + "hip_at_peak_deg"] = s.hip_at_peak_deg;
}

/// Head contact since the run's start [s] (NaN without one).
double head_contact_since_start(const RunResult& r) {
  if (!r.vehicle || !r.vehicle->first_contact_time_s || !r.vehicle->head_impact_time_s) return kNaN;
  return *r.vehicle->first_contact_time_s + *r.vehicle->head_impact_time_s - r.run.start_time_s;
}

void measure_impact(const std::string& model, const scenarios::CompareRun& run, const RunResult* passive, json& m) {
  const std::string k = "impact." + model + ".";
  measure_run(k, run, m);
  if (!run.result) return;
  const RunResult& r = *run.result;
  if (r.head) {
    m[k + "hic15"] = r.head->assessment.hic15.value;
    m[k + "head_peak_g"] = r.head->assessment.peak_g.value;
    m[k + "hic15_warning"] = r.head->warning;
  }
  if (r.vehicle) {
    m[k + "head_impact_time_ms"] = num(r.vehicle->head_impact_time_s, 1e3);
    m[k + "head_impact_zone"] = r.vehicle->head_impact_zone;
  }
  m[k + "femur_force_peak_N"] = num(r.bones.femur_force_peak_N);
  m[k + "tibia_force_peak_N"] = num(r.bones.tibia_force_peak_N);
  double strain = kNaN;
  for (const auto& s : r.bones.sections) strain = std::isfinite(strain) ? std::max(strain, s.peak_strain) : s.peak_strain;
  m[k + "bone_strain_max_pct"] = num(100.0 * strain);
  m[k + "patella_displacement_max_mm"] = num(r.bones.patella_displacement_max_m, 1e3);
  m[k + "patellar_ligament_strain_max_pct"] = num(r.bones.patellar_ligament_strain_max, 100.0);
  if (passive && passive != &r) {
    const double until = std::fmin(head_contact_since_start(r), head_contact_since_start(*passive));
    m[k + "head_path_rms_to_passive_mm"] =
        num(1e3 * path_rms_distance(r.traces.t_s, r.traces.series_or_empty("HC_x"), r.traces.series_or_empty("HC_z"),
                                    passive->traces.t_s, passive->traces.series_or_empty("HC_x"),
                                    passive->traces.series_or_empty("HC_z"),
                                    std::isfinite(until) ? until : std::numeric_limits<double>::infinity()));
  }
}

}  // namespace

double path_rms_distance(const std::vector<double>& t_a, const std::vector<double>& x_a, const std::vector<double>& z_a,
                         const std::vector<double>& t_b, const std::vector<double>& x_b, const std::vector<double>& z_b,
                         double until_s) {
  const std::size_t na = std::min({t_a.size(), x_a.size(), z_a.size()});
  const std::size_t nb = std::min({t_b.size(), x_b.size(), z_b.size()});
  if (na == 0 || nb < 2) return kNaN;
  const double a0 = t_a.front(), b0 = t_b.front();
  double sum = 0.0;
  std::size_t n = 0, j = 0;
  for (std::size_t i = 0; i < na; ++i) {
    const double s = t_a[i] - a0;
    if (s > until_s || s > t_b[nb - 1] - b0) break;
    while (j + 2 < nb && t_b[j + 1] - b0 < s) ++j;
    const double span = t_b[j + 1] - t_b[j];
    const double w = span > 0.0 ? std::clamp((s - (t_b[j] - b0)) / span, 0.0, 1.0) : 0.0;
    const double dx = x_a[i] - (x_b[j] + w * (x_b[j + 1] - x_b[j]));
    const double dz = z_a[i] - (z_b[j] + w * (z_b[j + 1] - z_b[j]));
    sum += dx * dx + dz * dz;
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : kNaN;
}

json measure(const PaperRuns& runs) {
  json m = json::object();
  for (const auto& [model, r] : runs.stress_strain) measure_stress_strain(model, r, m);
  if (runs.force_length) measure_force_length("ehtm_modified", *runs.force_length, m);
  for (const auto& [model, run] : runs.swings) measure_swing(model, run, m);
  const auto p = runs.impacts.find("passive");
  const RunResult* passive = p != runs.impacts.end() && p->second.result ? &*p->second.result : nullptr;
  for (const auto& [model, run] : runs.impacts) measure_impact(model, run, passive, m);
  return m;
}

}  // namespace ped::reproduce
