#include "scenarios/reproduce/paper_page.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/core/output.h"

namespace ped::reproduce {

namespace {

using scenarios::ReportPlot;
using scenarios::ReportSection;
using scenarios::ReportSeries;
using scenarios::RunResult;

constexpr const char* kModelColour[] = {"#1f77b4", "#d62728", "#2ca02c"};  // passive, 1d, hybrid
constexpr const char* kModels[] = {"passive", "1d", "hybrid"};
constexpr const char* kRateColour[] = {"#1f77b4", "#ff7f0e", "#d62728", "#9467bd", "#8c564b"};

const char* model_colour(const std::string& m) {
  for (std::size_t i = 0; i < std::size(kModels); ++i)
    if (m == kModels[i]) return kModelColour[i];
  return "#7f7f7f";
}

ReportPlot plot(std::string title, std::string x, std::string y, bool equal = false) {
  return ReportPlot{std::move(title), std::move(x), std::move(y), {}, std::nullopt, "", equal, {}};
}

/// Time since the run's start [ms].
std::vector<double> since_start_ms(const std::vector<double>& t) {
  std::vector<double> o(t);
  for (double& v : o) v = 1e3 * (v - (t.empty() ? 0.0 : t.front()));
  return o;
}

std::string paper_value(const PaperItem& it) {
  if (std::holds_alternative<double>(it.paper)) return format_value(std::get<double>(it.paper));
  return std::get<std::string>(it.paper);
}

std::string difference(const ItemOutcome& o) {
  if (!o.difference) return "";
  std::string s = fmt::format("{:+.4g}", *o.difference);
  if (o.relative) s += fmt::format(" ({:+.0f} %)", 100.0 * *o.relative);
  return s;
}

/// The items of one section as a table, with the row marks.
void item_table(const Reproduction& r, const std::string& section, ReportSection& sec) {
  sec.table.push_back({"quantity", "unit", "paper", "ours", "difference", "rule", "agree", "where they disagree: why"});
  for (const auto& o : r.outcomes) {
    const PaperItem& it = *o.item;
    if (it.section != section) continue;
    std::string ours = format_value(o.ours);
    if (o.other.is_number() || o.other.is_string()) ours += " (vs " + format_value(o.other) + ")";
    const std::string mark = !o.agrees ? "not measured" : *o.agrees ? "yes" : "no";
    sec.table.push_back({it.quantity, it.unit, paper_value(it), ours, difference(o), rule_text(it), mark,
                         o.agrees && *o.agrees ? "" : it.why});
    sec.row_class.push_back(!o.agrees ? "na" : *o.agrees ? "yes" : "no");
  }
}

void stress_strain_plots(const Reproduction& r, ReportSection& sec) {
  for (const auto& [model, res] : r.runs.stress_strain) {
    ReportPlot p = plot("Belly stress, " + model + " (crosses: the reference at the rate's fibre length)",
                        "belly strain [%]", "stress [kPa]");
    for (std::size_t k = 0; k < res.runs.size(); ++k) {
      const auto& run = res.runs[k];
      ReportSeries s{fmt::format("{:g} 1/s", run.rate), {}, {}, false, kRateColour[k % std::size(kRateColour)]};
      ReportSeries ref{"", {}, {}, true, kRateColour[k % std::size(kRateColour)]};
      for (const auto& row : run.rows) {
        s.x.push_back(100.0 * row.strain);
        s.y.push_back(1e-3 * row.stress);
        if (std::isfinite(row.reference)) {
          ref.x.push_back(100.0 * row.strain);
          ref.y.push_back(1e-3 * row.reference * run.stress_start);
        }
      }
      p.series.push_back(s);
      if (!ref.x.empty()) {
        ref.label = fmt::format("reference at {:g} 1/s", run.rate);
        p.series.push_back(scenarios::decimate(ref, 60));
      }
    }
    sec.plots.push_back(p);
  }
}

void necking_plot(const Reproduction& r, ReportSection& sec) {
  ReportPlot p = plot("Belly layer strains at the end of the fastest stretch (origin to insertion)", "layer", "strain [%]");
  std::size_t k = 0;
  for (const auto& [model, res] : r.runs.stress_strain) {
    if (res.runs.empty()) continue;
    const auto& run = res.runs.back();
    ReportSeries s{fmt::format("{} at {:g} 1/s", model, run.rate), {}, {}, false, kRateColour[k++ % std::size(kRateColour)]};
    for (std::size_t i = 0; i < run.layer_strains.size(); ++i) {
      s.x.push_back(static_cast<double>(i + 1));
      s.y.push_back(100.0 * run.layer_strains[i]);
    }
    p.series.push_back(s);
  }
  sec.plots.push_back(p);
}

void force_length_plot(const Reproduction& r, ReportSection& sec) {
  if (!r.runs.force_length) return;
  ReportPlot p = plot("Active force at q = 0.3 against the Hill curve", "l / l_CE,opt", "F_active / (q F_max)");
  ReportSeries ours{"hybrid volume (modified EHTM)", {}, {}, true, "#d62728"};
  ReportSeries hill{"EHTM Hill curve F_isom", {}, {}, false, "#555555"};
  ReportSeries fibre{"the fibres alone", {}, {}, true, "#1f77b4"};
  for (const auto& pt : r.runs.force_length->points) {
    if (pt.status != output::kNormal) continue;
    const double x = pt.l_active / r.runs.force_length_l_opt;
    ours.x.push_back(x), ours.y.push_back(pt.f_norm);
    hill.x.push_back(x), hill.y.push_back(pt.f_isom);
    fibre.x.push_back(x), fibre.y.push_back(pt.f_fibre_ce_norm);
  }
  p.series = {hill, ours, fibre};
  sec.plots.push_back(p);
}

void swing_plots(const Reproduction& r, ReportSection& sec) {
  ReportPlot knee = plot("Swing leg: included knee angle (177 deg: the paper's end of swing)", "t [ms]", "angle [deg]");
  ReportPlot hip = plot("Swing leg: included hip angle", "t [ms]", "angle [deg]");
  double t_end = 0.0;
  for (const auto& [model, run] : r.runs.swings) {
    if (!run.result) continue;
    const auto t = since_start_ms(run.result->traces.t_s);
    if (!t.empty()) t_end = std::max(t_end, t.back());
    knee.series.push_back({model, t, run.result->traces.series_or_empty("swing_knee_included"), false, model_colour(model)});
    hip.series.push_back({model, t, run.result->traces.series_or_empty("swing_hip_included"), false, model_colour(model)});
    if (run.result->swing)
      knee.series.push_back({model + " peak", {1e3 * run.result->swing->peak_time_s}, {run.result->swing->knee_at_peak_deg},
                             true, model_colour(model)});
  }
  knee.series.push_back({"177 deg", {0.0, t_end}, {177.0, 177.0}, false, "#888888"});
  sec.plots.push_back(knee);
  sec.plots.push_back(hip);
}

/// The vehicle's side profile up to 0.4 m beyond the landmarks' paths (the roof would stretch the plot).
ReportSeries profile_near(const RunResult& res, const ReportPlot& p) {
  double x_max = -1e9;
  for (const auto& s : p.series)
    for (double x : s.x)
      if (std::isfinite(x)) x_max = std::max(x_max, x);
  ReportSeries out{"vehicle profile", {}, {}, false, "#888888"};
  const auto& px = res.vehicle->profile_x_m;
  const auto& pz = res.vehicle->profile_z_m;
  for (std::size_t i = 0; i < px.size() && i < pz.size(); ++i)
    if (px[i] <= x_max + 0.4) out.x.push_back(px[i]), out.y.push_back(pz[i]);
  return out;
}

void trajectory_plots(const Reproduction& r, ReportSection& sec) {
  constexpr const char* kLandmarks[] = {"HC", "C7", "T12", "AC", "KR", "AR"};
  constexpr const char* kColours[] = {"#d62728", "#ff7f0e", "#9467bd", "#2ca02c", "#1f77b4", "#17becf"};
  for (const char* model : kModels) {
    const auto it = r.runs.impacts.find(model);
    if (it == r.runs.impacts.end() || !it->second.result) continue;
    const RunResult& res = *it->second.result;
    const char side = res.run.struck_side.empty() ? 'r' : res.run.struck_side[0];
    ReportPlot p = plot(std::string("Landmarks, ") + model + " (vehicle frame: x rearward, z up)", "x [m]", "z [m]", true);
    for (std::size_t k = 0; k < std::size(kLandmarks); ++k) {
      std::string name = kLandmarks[k];
      if (name == "AC") name = fmt::format("AC_{}", static_cast<char>(std::toupper(side)));
      else if (name == "KR" || name == "AR") name = fmt::format("{}{}", name[0], static_cast<char>(std::toupper(side)));
      p.series.push_back(
          {name, res.traces.series_or_empty(name + "_x"), res.traces.series_or_empty(name + "_z"), false, kColours[k]});
    }
    if (res.vehicle) p.series.push_back(profile_near(res, p));
    sec.plots.push_back(p);
  }
}

void head_plot(const Reproduction& r, ReportSection& sec) {
  ReportPlot p = plot("Head COG acceleration with each run's HIC15 window", "t since the restore [ms]", "a [g]");
  for (const char* model : kModels) {
    const auto it = r.runs.impacts.find(model);
    if (it == r.runs.impacts.end() || !it->second.result || !it->second.result->head) continue;
    const auto& res = *it->second.result;
    const auto& h = res.head->assessment;
    const double t0 = res.head->t_s.empty() ? 0.0 : res.head->t_s.front();
    p.series.push_back({model, since_start_ms(res.head->t_s), h.resultant_g, false, model_colour(model)});
    p.shades.push_back({1e3 * (h.hic15.t1_s - t0), 1e3 * (h.hic15.t2_s - t0),
                        fmt::format("{}: HIC15 = {:.1f}", model, h.hic15.value), model_colour(model)});
  }
  sec.plots.push_back(p);
}

void section_force_plots(const Reproduction& r, ReportSection& sec) {
  for (const bool femur : {true, false}) {
    ReportPlot p = plot(femur ? "Femur (struck side): section shear force" : "Lower leg (struck side): section shear force",
                        "t since the restore [ms]", "V [N]");
    for (const char* model : kModels) {
      const auto it = r.runs.impacts.find(model);
      if (it == r.runs.impacts.end() || !it->second.result) continue;
      const auto& res = *it->second.result;
      const std::string name = (femur ? res.bones.femur_section : res.bones.tibia_section) + "_shear_N";
      p.series.push_back(
          {model, since_start_ms(res.traces.t_s), res.traces.series_or_empty(name), false, model_colour(model)});
    }
    sec.plots.push_back(p);
  }
}

std::vector<std::vector<std::string>> runs_table(const Reproduction& r) {
  std::vector<std::vector<std::string>> t{{"run", "what", "status", "wall [s]", "folder"}};
  for (const auto& rec : r.runs.records)
    t.push_back({rec.name, rec.what, rec.reason.empty() ? rec.status : rec.status + ": " + rec.reason,
                 fmt::format("{:.0f}", rec.wall_time_s), rec.dir.empty() ? "-" : rec.name + "/"});
  return t;
}

}  // namespace

std::string format_value(const nlohmann::json& v) {
  if (v.is_null()) return "n/a";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number()) return fmt::format("{:.4g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>().empty() ? "(none)" : v.get<std::string>();
  return v.dump();
}

scenarios::Report paper_report(const Reproduction& r) {
  scenarios::Report rep;
  rep.title = "pedimpact reproduce paper";
  rep.subtitle = r.paper.title + (r.quick ? " · quick mode (coarser rig mesh, shorter rigs and swings)" : " · full mode");
  int agree = 0, disagree = 0, missing = 0, failed = 0;
  for (const auto& o : r.outcomes) {
    (!o.agrees ? missing : *o.agrees ? agree : disagree)++;
    if (o.item->check && !(o.agrees && *o.agrees)) ++failed;
  }
  rep.facts = {{"items compared", std::to_string(r.outcomes.size())},
               {"agree with the paper (direction or magnitude)", std::to_string(agree)},
               {"disagree (the reason is given)", std::to_string(disagree)},
               {"not measured", std::to_string(missing)},
               {"issue 14's checks failed", std::to_string(failed)},
               {"runs", fmt::format("{} ({})", r.runs.records.size(), r.runs_ok() ? "all in normal termination"
                                                                                  : "some in error termination")},
               {"wall time", fmt::format("{:.0f} s", r.wall_time_s)},
               {"paper file", r.paper.file}};
  rep.table = runs_table(r);
  for (const auto& ps : r.paper.sections) {
    ReportSection sec{ps.title, ps.text, {}, {}, {}};
    item_table(r, ps.id, sec);
    if (ps.id == "table1") stress_strain_plots(r, sec);
    if (ps.id == "figure6") necking_plot(r, sec);
    if (ps.id == "figure7") force_length_plot(r, sec);
    if (ps.id == "figure10") swing_plots(r, sec);
    if (ps.id == "figure12") trajectory_plots(r, sec);
    if (ps.id == "figure13") head_plot(r, sec);
    if (ps.id == "figure14") section_force_plots(r, sec);
    rep.sections.push_back(std::move(sec));
  }
  rep.footer = fmt::format(
      "pedimpact {} · the paper's numbers: {} · agreement is asked in direction and magnitude, not to the digit; no "
      "model parameter is tuned to the paper's numbers · each run's files and report.html are in its folder",
      output::version(), r.paper.file);
  return rep;
}

void write_paper_html(const Reproduction& r, const std::string& path) { scenarios::write_report(paper_report(r), path); }

}  // namespace ped::reproduce
