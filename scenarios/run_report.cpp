#include "scenarios/run_report.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/core/output.h"

namespace ped::scenarios {

namespace {

std::string num(const std::optional<double>& v, const char* fmt_s, double scale = 1.0) {
  return v ? fmt::format(fmt::runtime(fmt_s), *v * scale) : std::string("n/a");
}

const std::vector<double>& series(const RunResult& r, const std::string& name) {
  static const std::vector<double> none;
  const auto it = r.traces.series.find(name);
  return it == r.traces.series.end() ? none : it->second;
}

std::string soft_line(const RunResult& r) {
  if (!r.soft) return "AM50, rigid bones and lumped soft tissue (no soft muscle volumes)";
  const SoftFacts& s = *r.soft;
  return fmt::format("AM50 with soft leg muscles: {} volumes, {} nodes, {} tetrahedra, {:.2f} kg; smallest volume ratio "
                     "J {:.3f}, largest anchor error {:.2g} mm",
                     s.bodies, s.nodes, s.tets, s.mass_kg, s.min_volume_ratio.value_or(INFINITY),
                     s.anchor_error_max_m * 1e3);
}

std::string soft_contact_line(const VehicleFacts::Soft& sc) {
  return fmt::format("{} surface nodes of {} volumes (bones under them at bone radius + {:g} mm); first: {}; node force "
                     "peak {:.0f} N at {:.1f} ms",
                     sc.surface_nodes, sc.soft_bodies, 1e3 * sc.bone_cover_m,
                     sc.first_contact_body ? fmt::format("{} at {:.2f} ms", *sc.first_contact_body, 1e3 * *sc.first_contact_s)
                                           : std::string("none"),
                     sc.peak_normal_force_N, 1e3 * sc.peak_time_s);
}

std::vector<std::pair<std::string, std::string>> facts(const RunResult& r) {
  std::vector<std::pair<std::string, std::string>> f{
      {"status", r.ok() ? std::string(output::kNormal) : std::string(output::kError) + ": " + r.reason},
      {"simulated time",
       fmt::format("{:.1f} ms ({} steps of {:g} ms)", r.run.simulated_time_s * 1e3, r.run.steps, r.run.dt_s * 1e3)},
      {"body", soft_line(r)}};
  if (r.head) {
    const auto& h = r.head->assessment;
    f.push_back({"HIC15", fmt::format("{:.1f} (window {:.1f} – {:.1f} ms){}", h.hic15.value, h.hic15.t1_s * 1e3,
                                      h.hic15.t2_s * 1e3, r.head->warning.empty() ? "" : "; WARNING: " + r.head->warning)});
    f.push_back({"head acceleration peak", fmt::format("{:.1f} g", h.peak_g.value)});
    f.push_back({"AIS3+ risk (" + h.risk_curve + ")", fmt::format("{:.1f} %", 100 * h.risk.ais3plus)});
  }
  if (r.vehicle) {
    const auto& v = *r.vehicle;
    f.push_back({"head impact time", num(v.head_impact_time_s, "{:.1f} ms", 1e3)});
    f.push_back({"head impact zone", v.head_impact_zone});
    f.push_back({"WAD of head contact", num(v.wad_head_m, "{:.3f} m")});
    f.push_back({"head impact speed", num(v.head_impact_speed_mps, "{:.2f} m/s")});
  }
  const auto& b = r.bones;
  f.push_back({"femur shear force peak", num(b.femur_force_peak_N, "{:.0f} N")});
  f.push_back({"tibia shear force peak", num(b.tibia_force_peak_N, "{:.0f} N")});
  f.push_back({"femur bending moment peak", num(b.femur_moment_peak_Nm, "{:.0f} N·m")});
  f.push_back({"tibia bending moment peak", num(b.tibia_moment_peak_Nm, "{:.0f} N·m")});
  f.push_back({"knee bending max", num(b.knee_bending_max_deg, "{:.1f}°")});
  f.push_back({"bone fracture predicted", b.fracture ? "yes" : "no"});
  if (r.vehicle && r.vehicle->soft) f.push_back({"vehicle contact on the soft muscles", soft_contact_line(*r.vehicle->soft)});
  f.push_back({"energy balance error (max)", fmt::format("{:.2f} %", 100 * r.energy.error_max)});
  return f;
}

ReportSeries profile(const RunResult& r, const char* label) {
  return {label, r.vehicle->profile_x_m, r.vehicle->profile_z_m, false, "#888888"};
}

/// Landmark trajectories in the x-z plane of the vehicle frame (y-z without a vehicle), with the head contact.
ReportPlot trajectory_plot(const RunResult& r) {
  const bool car = r.vehicle.has_value();
  ReportPlot p{car ? "Landmark trajectories, vehicle frame (x rearward, z up)" : "Landmark trajectories (y, z)",
               car ? "x [m]" : "y [m]", "z [m]", {}, std::nullopt, "", true};
  for (const auto& l : {"HC", "T12", "AC_R", "KR", "AR", "AC_L", "KL", "AL"})
    if (r.traces.series.count(std::string(l) + "_x"))
      p.series.push_back({l, series(r, std::string(l) + "_x"), series(r, std::string(l) + "_z"), false, ""});
  if (car) {
    if (const auto& hp = r.vehicle->head_contact_point_V)
      p.series.push_back({"head contact", {hp->first}, {hp->second}, true, "#000000"});
    p.series.push_back(profile(r, "vehicle profile"));
  }
  return p;
}

std::vector<ReportPlot> time_plots(const RunResult& r, const std::vector<double>& t_ms) {
  std::vector<ReportPlot> out;
  if (r.head) {
    const auto& h = r.head->assessment;
    std::vector<double> ht_ms;
    for (double t : r.head->t_s) ht_ms.push_back(t * 1e3);
    out.push_back({"Head COG acceleration (resultant, CFC " + fmt::format("{:g}", h.cfc_hz) + ")", "t [ms]", "a [g]",
                   {{"resultant", ht_ms, h.resultant_g, false, ""}}, std::pair{h.hic15.t1_s * 1e3, h.hic15.t2_s * 1e3},
                   fmt::format("HIC15 = {:.1f}", h.hic15.value), false});
  }
  ReportPlot sec{"Section shear force (resultant)", "t [ms]", "V [N]", {}, std::nullopt, "", false};
  ReportPlot mom{"Section bending moment (resultant)", "t [ms]", "M [N·m]", {}, std::nullopt, "", false};
  for (const auto& s : r.bones.sections) {
    if (!r.traces.series.count(s.name + "_shear_N")) continue;
    sec.series.push_back({s.name, t_ms, series(r, s.name + "_shear_N"), false, ""});
    mom.series.push_back({s.name, t_ms, series(r, s.name + "_moment_Nm"), false, ""});
  }
  out.push_back(sec);
  out.push_back(mom);
  if (r.vehicle) {
    ReportPlot zp{"Contact force per vehicle zone", "t [ms]", "F [N]", {}, std::nullopt, "", false};
    for (const auto& z : r.vehicle->zones) zp.series.push_back({z.name, t_ms, series(r, "zone_" + z.name), false, ""});
    out.push_back(zp);
  }
  ReportPlot kp{"Struck-side knee", "t [ms]", "angle [deg]", {}, std::nullopt, "", false};
  const std::string knee = "knee_" + r.run.struck_side.substr(0, 1) + "_";
  for (const char* c : {"flexion", "varus"})
    if (r.traces.series.count(knee + c)) kp.series.push_back({knee + c, t_ms, series(r, knee + c), false, ""});
  out.push_back(kp);
  out.push_back({"Energy", "t [ms]", "E [J]",
                 {{"kinetic", t_ms, series(r, "energy_kinetic"), false, ""},
                  {"balance error", t_ms, series(r, "energy_error"), false, ""}},
                 std::nullopt, "", false});
  return out;
}

}  // namespace

Report run_report(const RunResult& r) {
  Report rep;
  const RunFacts& f = r.run;
  rep.title = fmt::format("pedimpact run: {}", r.scenario);
  rep.subtitle = r.vehicle ? fmt::format("{} at {:.0f} km/h, AM50 {} posture, struck {}, {} muscles, {} backend",
                                         r.vehicle->type, r.vehicle->speed_kmh, f.body_posture, f.struck_side, f.muscles,
                                         f.backend)
                           : fmt::format("no vehicle, AM50 {} posture, {} backend", f.body_posture, f.backend);
  rep.facts = facts(r);
  std::vector<double> t_ms;
  for (double t : r.traces.t_s) t_ms.push_back(t * 1e3);
  rep.plots.push_back(trajectory_plot(r));
  for (auto& p : time_plots(r, t_ms)) rep.plots.push_back(std::move(p));
  const bool car = r.vehicle.has_value();
  for (const auto& snap : r.traces.snapshots) {
    ReportPlot sp{fmt::format("t = {:.0f} ms", snap.t_s * 1e3), car ? "x [m]" : "y [m]", "z [m]", {}, std::nullopt, "", true};
    sp.series.push_back({"body", snap.x_m, snap.z_m, false, "#1f77b4"});
    if (car) sp.series.push_back(profile(r, "vehicle"));
    rep.snapshots.push_back(sp);
  }
  rep.footer = fmt::format("pedimpact {} · scenario {} · {} · vehicle numbers: {}", output::version(), r.scenario_file,
                           f.engine, car ? r.vehicle->status : "no vehicle");
  return rep;
}

}  // namespace ped::scenarios
