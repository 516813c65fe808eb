// comparison.html of `pedimpact compare` (compare.h write_comparison_html()).
#include <fmt/format.h>

#include <cmath>
#include <functional>

#include "engine/core/output.h"
#include "scenarios/compare.h"
#include "scenarios/report.h"

namespace ped::scenarios {

namespace {

// The report's palette, one colour per run, so that a run's lines and its HIC15 window match.
constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

const char* colour(std::size_t i) { return kPalette[i % std::size(kPalette)]; }

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> o(v);
  for (double& x : o) x *= k;
  return o;
}

/// A headline quantity: its name, unit and format, and how to read it from a result.
struct Headline {
  const char* name;
  const char* fmt;  ///< for the value (already scaled)
  double scale;
  std::function<std::optional<double>(const RunResult&)> get;
};

std::vector<Headline> headlines() {
  using R = const RunResult&;
  const auto head = [](R r) { return r.head ? &r.head->assessment : nullptr; };
  const auto veh = [](R r) { return r.vehicle ? &*r.vehicle : nullptr; };
  return {
      {"HIC15", "{:.1f}", 1.0, [=](R r) { return head(r) ? std::optional(head(r)->hic15.value) : std::nullopt; }},
      {"head acceleration peak [g]", "{:.1f}", 1.0,
       [=](R r) { return head(r) ? std::optional(head(r)->peak_g.value) : std::nullopt; }},
      {"head impact time [ms]", "{:.1f}", 1e3, [=](R r) { return veh(r) ? veh(r)->head_impact_time_s : std::nullopt; }},
      {"WAD of head contact [m]", "{:.3f}", 1.0, [=](R r) { return veh(r) ? veh(r)->wad_head_m : std::nullopt; }},
      {"head impact speed [m/s]", "{:.2f}", 1.0, [=](R r) { return veh(r) ? veh(r)->head_impact_speed_mps : std::nullopt; }},
      {"femur shear force peak [N]", "{:.0f}", 1.0, [](R r) { return r.bones.femur_force_peak_N; }},
      {"femur bending moment peak [N·m]", "{:.0f}", 1.0, [](R r) { return r.bones.femur_moment_peak_Nm; }},
      {"tibia shear force peak [N]", "{:.0f}", 1.0, [](R r) { return r.bones.tibia_force_peak_N; }},
      {"tibia bending moment peak [N·m]", "{:.0f}", 1.0, [](R r) { return r.bones.tibia_moment_peak_Nm; }},
      {"knee bending max [deg]", "{:.1f}", 1.0, [](R r) { return r.bones.knee_bending_max_deg; }},
      {"energy balance error [%]", "{:.2f}", 100.0, [](R r) { return std::optional(r.energy.error_max); }},
      {"wall time [s]", "{:.1f}", 1.0, [](R r) { return std::optional(r.run.wall_time_s); }},
  };
}

/// "value" for the first run, "value (Δ +d, +p %)" for the others.
std::string cell(const Headline& h, const std::optional<double>& v, const std::optional<double>& first, bool is_first) {
  if (!v) return "n/a";
  const double x = *v * h.scale;
  std::string s = fmt::format(fmt::runtime(h.fmt), x);
  if (is_first || !first) return s;
  const double x0 = *first * h.scale, d = x - x0;
  s += " (Δ " + std::string(d >= 0 ? "+" : "") + fmt::format(fmt::runtime(h.fmt), d);
  if (std::abs(x0) > 0) s += fmt::format(", {:+.1f} %", 100.0 * d / std::abs(x0));
  return s + ")";
}

std::vector<std::vector<std::string>> table(const std::vector<CompareRun>& runs) {
  std::vector<std::vector<std::string>> t{{""}};
  std::vector<std::string> status{"status"}, zone{"head impact zone"}, fracture{"bone fracture predicted"};
  for (const auto& r : runs) {
    t[0].push_back(r.variant.name);
    status.push_back(r.result ? (r.result->ok() ? r.result->status : r.result->status + ": " + r.result->reason)
                              : std::string(output::kError) + ": " + r.error);
    zone.push_back(r.result && r.result->vehicle ? r.result->vehicle->head_impact_zone : "n/a");
    fracture.push_back(r.result ? (r.result->bones.fracture ? "yes" : "no") : "n/a");
  }
  t.push_back(status);
  const CompareRun* first = runs.empty() || !runs.front().result ? nullptr : &runs.front();
  for (const auto& h : headlines()) {
    std::vector<std::string> row{h.name};
    const std::optional<double> f = first ? h.get(*first->result) : std::nullopt;
    for (std::size_t i = 0; i < runs.size(); ++i)
      row.push_back(runs[i].result ? cell(h, h.get(*runs[i].result), f, i == 0) : "n/a");
    t.push_back(row);
  }
  t.push_back(zone);
  t.push_back(fracture);
  return t;
}

/// One plot with a series per run: y(trace) against t [ms] at the output samples.
ReportPlot overlay(const std::vector<CompareRun>& runs, const std::string& title, const std::string& y_label,
                   const std::function<std::string(const RunResult&)>& trace_name) {
  ReportPlot p{title, "t [ms]", y_label, {}, std::nullopt, "", false, {}};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].result) continue;
    const RunResult& r = *runs[i].result;
    p.series.push_back(
        {runs[i].variant.name, scaled(r.traces.t_s, 1e3), r.traces.series_or_empty(trace_name(r)), false, colour(i)});
  }
  return p;
}

std::vector<ReportPlot> plots(const std::vector<CompareRun>& runs) {
  std::vector<ReportPlot> out;
  ReportPlot traj{"Head COG trajectory, vehicle frame (x rearward, z up)", "x [m]", "z [m]", {}, std::nullopt, "", true, {}};
  ReportPlot acc{"Head COG acceleration (resultant) with each run's HIC15 window", "t [ms]", "a [g]", {}, std::nullopt, "",
                 false, {}};
  const RunResult* with_car = nullptr;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].result) continue;
    const RunResult& r = *runs[i].result;
    if (r.vehicle && !with_car) with_car = &r;
    traj.series.push_back(
        {runs[i].variant.name, r.traces.series_or_empty("HC_x"), r.traces.series_or_empty("HC_z"), false, colour(i)});
    if (r.head) {
      const auto& h = r.head->assessment;
      acc.series.push_back({runs[i].variant.name, scaled(r.head->t_s, 1e3), h.resultant_g, false, colour(i)});
      acc.shades.push_back({h.hic15.t1_s * 1e3, h.hic15.t2_s * 1e3,
                            fmt::format("{}: HIC15 = {:.1f}", runs[i].variant.name, h.hic15.value), colour(i)});
    }
  }
  if (with_car)
    traj.series.push_back({"vehicle profile", with_car->vehicle->profile_x_m, with_car->vehicle->profile_z_m, false, "#888888"});
  out.push_back(traj);
  out.push_back(acc);
  const auto sec = [](bool femur, const char* what) {
    return [=](const RunResult& r) { return (femur ? r.bones.femur_section : r.bones.tibia_section) + what; };
  };
  out.push_back(overlay(runs, "Femur (struck side): section shear force", "V [N]", sec(true, "_shear_N")));
  out.push_back(overlay(runs, "Femur (struck side): section bending moment", "M [N·m]", sec(true, "_moment_Nm")));
  out.push_back(overlay(runs, "Tibia (struck side): section shear force", "V [N]", sec(false, "_shear_N")));
  out.push_back(overlay(runs, "Tibia (struck side): section bending moment", "M [N·m]", sec(false, "_moment_Nm")));
  const auto knee = [](const char* c) {
    return [=](const RunResult& r) { return "knee_" + r.run.struck_side.substr(0, 1) + "_" + c; };
  };
  out.push_back(overlay(runs, "Struck-side knee flexion", "angle [deg]", knee("flexion")));
  out.push_back(overlay(runs, "Struck-side knee varus (bending)", "angle [deg]", knee("varus")));
  return out;
}

}  // namespace

void write_comparison_html(const std::string& scenario, const std::vector<CompareRun>& runs, const std::string& path) {
  Report rep;
  rep.title = fmt::format("pedimpact compare: {}", scenario);
  std::vector<std::string> names;
  for (const auto& r : runs) names.push_back(r.variant.name);
  rep.subtitle = fmt::format("{} runs: {}; differences are to the first", runs.size(), fmt::join(names, ", "));
  for (const auto& r : runs)
    rep.facts.push_back({r.variant.name, r.variant.overrides.empty() ? "(the scenario as it is)"
                                                                     : fmt::format("{}", fmt::join(r.variant.overrides, ", "))});
  rep.table = table(runs);
  rep.plots = plots(runs);
  rep.footer = fmt::format("pedimpact {} · each run's own files and report.html are in its folder", output::version());
  write_report(rep, path);
}

}  // namespace ped::scenarios
