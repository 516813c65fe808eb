// Regression tier (not validation): the shipped scenarios' and muscle rigs' outputs pinned to stored references
// of the code's own earlier results, so there is no independent source; a failure says the numbers changed, not
// that they are wrong. Each case runs in-process without files (run_scenario(s, nullptr, ...), muscles::run_rig).
//
// Cases (one reference file each, tests/regression/references/CASE.json):
//   tb024-bullet-NAME  scenarios/tb024/NAME.yaml (12 files), rigid body: body.soft_muscles=false     (~1 s each)
//   tb024-ode-NAME     the same on ode: body.soft_muscles=false, simulation.backend=ode             (~1 s each)
//   paper-fcr-20kmh    scenarios/paper-fcr-20kmh.yaml with its defaults (soft leg muscles, 8/2 mesh) (~15-20 s)
//   standing           scenarios/standing.yaml with its defaults (soft muscles, 12/3 mesh) but SHORTENED to
//                      simulation.duration_s=0.1 (the file has 1.0 s)                                (~5-10 s)
//   gait-start         scenarios/gait-start.yaml with its defaults (soft muscles, 12/3 mesh) but SHORTENED to
//                      simulation.duration_s=0.1 (the file has 0.5 s)                                (~5-10 s)
//   rig-NAME           data/muscles/rigs/NAME.yaml through muscles::load_rig / run_rig (RigResult headline values)
// Shortened because the whole label must stay under about 2 minutes on one core; 0.1 s goes through the same
// code paths (soft bodies, posture hold, hip fixed, energy audit) as the full runs. The reference files say so.
//
// Quantities: impacts the summary.json keys (status, steps, HIC15 and window, HIC36, head peak, head impact
// time, zone, WAD, speed, first contact, femur/tibia force and moment peaks, knee, fracture, energy error, soft
// J min, whether summary.json warns that the HIC15 window is a spike) and the head COG trajectory in the
// vehicle frame every 10 ms (RunResult traces HC_x, HC_z); standing and gait-start the COM and head height
// changes, the soft J min and the energy error; the rigs F_MTC peak and final, v_CE and v_MTC minima, q peak,
// final l_MTC (force_length: its points, active peak and passive force).
// Tolerances, one per quantity with unit and why: tests/regression/tolerances.yaml.
//
// Regeneration, on purpose only: with PED_REGENERATE_REFERENCES=1 every case writes its reference file, prints
// each quantity that changed beyond its tolerance, and is marked skipped ("references regenerated: review the
// diff before committing"); bash tests/regression/regenerate.sh BUILD_DIR does that. Without the variable a
// missing or stale reference is a failure.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <spdlog/logger.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bodies/assemble.h"
#include "muscles/rig.h"
#include "scenarios/recorders.h"
#include "scenarios/run.h"
#include "scenarios/scenario.h"
#include "scenarios/sim.h"
#include "scenarios/summary.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace ped::scenarios;

const fs::path kSource = PED_SOURCE_DIR;
const fs::path kReferences = kSource / "tests/regression/references";
const fs::path kTolerances = kSource / "tests/regression/tolerances.yaml";
constexpr const char* kRegenerateHint = "bash tests/regression/regenerate.sh BUILD_DIR";
constexpr double kTrajectoryPeriod = 0.010;  ///< decimation of the head trajectory [s]

bool regenerating() {
  const char* v = std::getenv("PED_REGENERATE_REFERENCES");
  return v != nullptr && std::string(v) == "1";
}

// ---- tolerances --------------------------------------------------------------------------------------------

struct Tolerance {
  std::string kind;  ///< relative | absolute | exact
  double value = 0.0, floor = 0.0;
  std::string unit, why;

  double allowed(double reference) const {
    return kind == "relative" ? std::max(value * std::abs(reference), floor) : value;
  }
  std::string describe() const {
    const std::string u = unit == "-" ? "" : " " + unit;
    if (kind == "relative") return fmt::format("{:g} % relative, at least {:g}{}", 100.0 * value, floor, u);
    if (kind == "absolute") return fmt::format("{:g}{} absolute", value, u);
    return "exact";
  }
};

/// tests/regression/tolerances.yaml, read once. Throws std::runtime_error naming the entry for a bad one.
const std::map<std::string, Tolerance>& tolerances() {
  static const std::map<std::string, Tolerance> table = [] {
    std::map<std::string, Tolerance> t;
    const YAML::Node root = YAML::LoadFile(kTolerances.string());
    for (const auto& kv : root["quantities"]) {
      const std::string name = kv.first.as<std::string>();
      const YAML::Node& n = kv.second;
      Tolerance tol;
      tol.kind = n["kind"].as<std::string>("");
      tol.unit = n["unit"].as<std::string>("");
      tol.why = n["why"].as<std::string>("");
      if (tol.kind != "relative" && tol.kind != "absolute" && tol.kind != "exact")
        throw std::runtime_error(fmt::format("{}: {}.kind: expected relative, absolute or exact, found '{}'",
                                             kTolerances.string(), name, tol.kind));
      if (tol.unit.empty() || tol.why.empty())
        throw std::runtime_error(fmt::format("{}: {}: needs a unit and a why", kTolerances.string(), name));
      if (tol.kind != "exact") {
        tol.value = n["value"].as<double>(-1.0);
        tol.floor = n["floor"].as<double>(0.0);
        if (!(tol.value > 0.0) || tol.floor < 0.0)
          throw std::runtime_error(fmt::format("{}: {}: value must be > 0 and floor >= 0", kTolerances.string(), name));
      }
      t[name] = tol;
    }
    if (t.empty()) throw std::runtime_error(kTolerances.string() + ": no quantities");
    return t;
  }();
  return table;
}

// ---- comparison ----------------------------------------------------------------------------------------------

/// " m", " N m"; nothing for a dimensionless "-".
std::string with_unit(const std::string& unit) { return unit.empty() || unit == "-" ? "" : " " + unit; }

std::string show(const json& v, const std::string& unit) {
  if (v.is_null()) return "null";
  if (v.is_string()) return "\"" + v.get<std::string>() + "\"";
  if (v.is_number_float()) return fmt::format("{:.9g}{}", v.get<double>(), with_unit(unit));
  if (v.is_number()) return v.dump() + with_unit(unit);
  return v.dump();
}

/// Differences between a reference and a result beyond their tolerances, one message each: case, quantity,
/// value, reference, difference and tolerance with units.
std::vector<std::string> differences(const std::string& name, const json& ref, const json& now) {
  std::vector<std::string> out;
  const auto& tol = tolerances();
  const auto tolerance_of = [&](const std::string& q) -> const Tolerance* {
    const auto it = tol.find(q);
    if (it == tol.end()) {
      out.push_back(fmt::format("{}: {}: no tolerance in {} (add one with its unit and why)", name, q,
                                kTolerances.string()));
      return nullptr;
    }
    return &it->second;
  };
  // One value against its reference.
  const auto compare = [&](const std::string& q, const json& r, const json& v, const Tolerance& t,
                           const std::string& where) -> std::optional<std::string> {
    const std::string head = fmt::format("{}: {}{}", name, q, where);
    if (t.kind == "exact" || !r.is_number() || !v.is_number()) {
      if (r == v) return std::nullopt;
      return fmt::format("{} = {}, reference {} ({})", head, show(v, t.unit), show(r, t.unit),
                         t.kind == "exact" ? "tolerance: exact" : "not both numbers");
    }
    const double a = r.get<double>(), b = v.get<double>(), d = std::abs(b - a), lim = t.allowed(a);
    if (d <= lim) return std::nullopt;
    return fmt::format("{} = {}, reference {}, |difference| {:.4g}{} > tolerance {:.4g}{} ({})", head,
                       show(v, t.unit), show(r, t.unit), d, with_unit(t.unit), lim, with_unit(t.unit), t.describe());
  };

  const json& rq = ref.value("quantities", json::object());
  const json& nq = now.value("quantities", json::object());
  for (const auto& [q, r] : rq.items()) {
    const Tolerance* t = tolerance_of(q);
    if (!nq.contains(q)) {
      out.push_back(fmt::format("{}: {}: in the reference ({}) but not given by the run", name, q,
                                show(r, t ? t->unit : "")));
      continue;
    }
    if (!t) continue;
    if (auto m = compare(q, r, nq[q], *t, "")) out.push_back(*m);
  }
  for (const auto& [q, v] : nq.items())
    if (!rq.contains(q))
      out.push_back(fmt::format("{}: {} = {}: given by the run but not in the reference (regenerate: {})", name, q,
                                v.dump(), kRegenerateHint));

  // The trajectory: the worst point of each series, and how many points are beyond.
  const json& rt = ref.value("trajectory", json::object());
  const json& nt = now.value("trajectory", json::object());
  if (rt.is_object() != nt.is_object() || rt.size() != nt.size())
    out.push_back(fmt::format("{}: trajectory: the reference has {} series, the run {}", name, rt.size(), nt.size()));
  for (const auto& [series, r] : rt.items()) {
    if (!r.is_array()) continue;
    const std::string q = "trajectory." + series;
    const Tolerance* t = tolerance_of(q);
    if (!t) continue;
    if (!nt.contains(series) || nt[series].size() != r.size()) {
      out.push_back(fmt::format("{}: {}: {} points in the reference, {} in the run", name, q, r.size(),
                                nt.contains(series) ? nt[series].size() : 0));
      continue;
    }
    std::optional<std::string> worst;
    double worst_d = -1.0;
    int beyond = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const json& v = nt[series][i];
      const std::string at =
          rt.contains("t_s") && i < rt["t_s"].size() ? fmt::format("[t = {:.3f} s]", rt["t_s"][i].get<double>()) : "";
      if (auto m = compare(q, r[i], v, *t, at)) {
        ++beyond;
        const double d = r[i].is_number() && v.is_number() ? std::abs(v.get<double>() - r[i].get<double>()) : 1e300;
        if (d > worst_d) {
          worst_d = d;
          worst = m;
        }
      }
    }
    if (worst) out.push_back(fmt::format("{} (worst of {} of {} points beyond the tolerance)", *worst, beyond, r.size()));
  }
  return out;
}

// ---- reference files ---------------------------------------------------------------------------------------

std::string first_line(const std::string& cmd) {
  std::string s;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    if (std::fgets(buf, sizeof buf, p)) s = buf;
    ::pclose(p);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

#if defined(__clang__)
constexpr const char* kCompiler = "clang " __clang_version__;
#elif defined(__GNUC__)
constexpr const char* kCompiler = "gcc " __VERSION__;
#else
constexpr const char* kCompiler = "unknown";
#endif

json generated_at() {
  const std::string git = "git -C '" + kSource.string() + "' ";
  const std::string commit = first_line(git + "rev-parse HEAD 2>/dev/null");
  const bool modified = !first_line(git + "status --porcelain --untracked-files=no 2>/dev/null").empty();
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"commit", commit.empty() ? "unknown" : commit},
          {"working_tree", commit.empty() ? "unknown" : modified ? "with uncommitted changes" : "clean"},
          {"date", date},
          {"compiler", kCompiler}};
}

/// Numbers as written to a reference: 10 significant digits (far below every tolerance, and readable).
json rounded(double v) {
  if (!std::isfinite(v)) return json();
  return std::stod(fmt::format("{:.10g}", v));
}

void round_numbers(json& j) {
  if (j.is_number_float())
    j = rounded(j.get<double>());
  else if (j.is_object() || j.is_array())
    for (auto& e : j) round_numbers(e);
}

/// Compares `now` (a reference file's content without its "generated" block) with the stored reference, or
/// (PED_REGENERATE_REFERENCES=1) writes it and prints what changed. Returns true when it regenerated.
bool check_or_regenerate(const std::string& name, json now) {
  round_numbers(now);
  const fs::path file = kReferences / (name + ".json");
  std::optional<json> ref;
  if (fs::exists(file)) {
    std::ifstream in(file);
    try {
      ref = json::parse(in);
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": " << file.string() << " is not valid JSON (" << e.what() << ")";
      if (!regenerating()) return false;
    }
  }
  if (regenerating()) {
    if (!ref)
      std::printf("[regenerate] %s: new reference file %s\n", name.c_str(), file.string().c_str());
    else {
      const auto d = differences(name, *ref, now);
      for (const auto& m : d)
        std::printf("[regenerate] changed beyond its tolerance (value: this run, reference: the old file): %s\n", m.c_str());
      if (d.empty()) std::printf("[regenerate] %s: every quantity within its tolerance of the old reference\n", name.c_str());
    }
    std::fflush(stdout);
    now["generated"] = generated_at();
    fs::create_directories(kReferences);
    std::ofstream(file) << now.dump(2) << "\n";
    return true;
  }
  if (!ref) {
    ADD_FAILURE() << name << ": no reference file " << file.string() << "; generate it on purpose with "
                  << kRegenerateHint << " and review it before committing";
    return false;
  }
  for (const char* k : {"scenario_file", "overrides", "rig_file"})
    if (ref->value(k, json()) != now.value(k, json()))
      ADD_FAILURE() << name << ": the reference was made for " << k << " = " << ref->value(k, json()).dump()
                    << ", the case runs " << now.value(k, json()).dump() << " (regenerate: " << kRegenerateHint << ")";
  const auto d = differences(name, *ref, now);
  for (const auto& m : d) ADD_FAILURE() << m;
  if (!d.empty())
    std::printf("%s: %zu difference(s) to %s (generated at %s). If the model changed on purpose, regenerate with %s\n",
                name.c_str(), d.size(), file.string().c_str(), ref->value("generated", json()).dump().c_str(),
                kRegenerateHint);
  return false;
}

// ---- scenario cases ----------------------------------------------------------------------------------------

struct ScenarioCase {
  std::string name;                ///< reference file stem, e.g. tb024-bullet-fcr-30kmh
  std::string file;                ///< relative to the repository, e.g. scenarios/tb024/fcr-30kmh.yaml
  std::vector<std::string> set;    ///< --set overrides
  std::string note;                ///< how it differs from the file's defaults
};

void PrintTo(const ScenarioCase& c, std::ostream* os) { *os << c.name; }

std::vector<ScenarioCase> scenario_cases() {
  std::vector<std::string> tb024;
  for (const auto& e : fs::directory_iterator(kSource / "scenarios/tb024"))
    if (e.path().extension() == ".yaml") tb024.push_back(e.path().stem().string());
  std::sort(tb024.begin(), tb024.end());
  std::vector<ScenarioCase> c;
  for (const auto& n : tb024)
    c.push_back({"tb024-bullet-" + n, "scenarios/tb024/" + n + ".yaml", {"body.soft_muscles=false"},
                 "rigid body on bullet"});
  for (const auto& n : tb024)
    c.push_back({"tb024-ode-" + n, "scenarios/tb024/" + n + ".yaml",
                 {"body.soft_muscles=false", "simulation.backend=ode"}, "rigid body on ode"});
  c.push_back({"paper-fcr-20kmh", "scenarios/paper-fcr-20kmh.yaml", {},
               "the file's defaults: soft leg muscles on bullet, 8/2 mesh"});
  c.push_back({"standing", "scenarios/standing.yaml", {"simulation.duration_s=0.1"},
               "the file's defaults (soft leg muscles on bullet, 12/3 mesh) but SHORTENED to 0.1 s (the file has "
               "1.0 s) to keep the regression tier under about 2 minutes"});
  c.push_back({"gait-start", "scenarios/gait-start.yaml", {"simulation.duration_s=0.1"},
               "the file's defaults (soft leg muscles on bullet, 12/3 mesh) but SHORTENED to 0.1 s (the file has "
               "0.5 s) to keep the regression tier under about 2 minutes"});
  return c;
}

std::string gtest_name(std::string s) {
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

/// Picks summary.json's keys (the same names as the file; put_summary() makes both).
json summary_quantities(const RunResult& r, const std::vector<std::string>& keys) {
  json sm = json::object();
  put_summary(r, sm);
  sm["status"] = r.status;
  const json flat = summary_scalars(sm);
  json q = json::object();
  for (const auto& k : keys)
    if (flat.contains(k)) q[k] = flat[k];
  return q;
}

/// The head COG trajectory every 10 ms from the output-rate traces (vehicle frame with a vehicle).
json head_trajectory(const RunResult& r) {
  json t = json::array(), x = json::array(), z = json::array();
  const auto& ts = r.traces.t_s;
  const auto sx = r.traces.series.find("HC_x"), sz = r.traces.series.find("HC_z");
  if (sx == r.traces.series.end() || sz == r.traces.series.end()) return json::object();
  for (std::size_t i = 0; i < ts.size() && i < sx->second.size() && i < sz->second.size(); ++i) {
    const double k = ts[i] / kTrajectoryPeriod;
    if (std::abs(k - std::round(k)) > 1e-6) continue;
    t.push_back(std::round(k) * kTrajectoryPeriod);
    x.push_back(sx->second[i]);
    z.push_back(sz->second[i]);
  }
  return {{"t_s", t}, {"HC_x_m", x}, {"HC_z_m", z}};
}

const std::vector<std::string> kImpactKeys = {
    "status", "steps", "hic15", "hic15_t1_s", "hic15_t2_s", "hic36", "head_acc_peak_g", "hic15_head_contact_share",
    "head_impact_time_s", "head_impact_zone", "wad_head_m", "head_impact_speed_mps", "first_contact_time_s",
    "first_contact_zone", "femur_force_peak_N", "femur_moment_peak_Nm", "tibia_force_peak_N", "tibia_moment_peak_Nm",
    "knee_bending_max_deg", "knee_shear_max_m", "bone_fracture", "energy_error_max", "soft_min_volume_ratio"};
const std::vector<std::string> kStillKeys = {"status", "steps", "energy_error_max", "soft_min_volume_ratio"};

using ped::scenarios::whole_body_com;  // bones and soft nodes, as the run's com recorder [m]

class ScenarioRegression : public ::testing::TestWithParam<ScenarioCase> {};

TEST_P(ScenarioRegression, MatchesItsReference) {
  const ScenarioCase& c = GetParam();
  ASSERT_NO_THROW(tolerances()) << "tests/regression/tolerances.yaml";
  const Scenario s = load_scenario((kSource / c.file).string(), c.set);
  json now = {{"case", c.name}, {"scenario_file", c.file}, {"overrides", c.set}, {"note", c.note}};
  RunResult r;
  if (s.vehicle) {
    RunOptions opt;
    opt.report = false;
    r = run_scenario(s, nullptr, opt);
    now["quantities"] = summary_quantities(r, kImpactKeys);
    now["quantities"]["hic15_spike_warning"] =
        r.head.has_value() && (r.head->warning_kind == "spike" || r.head->warning_kind == "no_head_contact");
    now["trajectory"] = head_trajectory(r);
    now["trajectory_frame"] = "vehicle frame V (x rearward, z up), head COG (HC), every 10 ms";
  } else {
    // No vehicle: the run's own stages (build_sim + run_sim, no files) with the COM read at every output sample.
    spdlog::logger quiet("regression");  // no sinks
    const std::unique_ptr<Sim> sim = build_sim(s, PED_DATA_DIR, quiet);
    const double z0 = whole_body_com(*sim).z();
    double z_last = z0, drop_max = 0.0;
    RunOptions opt;
    opt.report = false;
    opt.on_sample = [&](double) {
      z_last = whole_body_com(*sim).z();
      drop_max = std::max(drop_max, z0 - z_last);
      return true;
    };
    r = run_sim(*sim, nullptr, opt, quiet);
    json q = summary_quantities(r, kStillKeys);
    q["com_z_start_m"] = z0;
    q["com_z_change_m"] = z_last - z0;
    q["com_z_drop_max_m"] = drop_max;
    const auto hz = r.traces.series.find("HC_z");
    if (hz != r.traces.series.end() && !hz->second.empty()) q["head_z_change_m"] = hz->second.back() - hz->second.front();
    now["quantities"] = q;
    now["trajectory"] = head_trajectory(r);
    now["trajectory_frame"] = "ground frame (y lateral as x, z up), head COG (HC), every 10 ms";
  }
  now["engine"] = r.run.engine;
  if (!r.ok()) std::printf("%s: %s: %s\n", c.name.c_str(), r.status.c_str(), r.reason.c_str());
  std::printf("%s: %lld steps in %.2f s wall\n", c.name.c_str(), static_cast<long long>(r.run.steps), r.run.wall_time_s);
  if (check_or_regenerate(c.name, now)) GTEST_SKIP() << "references regenerated: review the diff before committing";
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioRegression, ::testing::ValuesIn(scenario_cases()),
                         [](const auto& p) { return gtest_name(p.param.name); });

// ---- muscle rigs -------------------------------------------------------------------------------------------

std::vector<std::string> rig_files() {
  std::vector<std::string> f;
  for (const auto& e : fs::directory_iterator(kSource / "data/muscles/rigs"))
    // the single-volume rigs (rig: soft_*, ped::soft_rig) take minutes: their checks are tests/bodies_soft_rig's
    if (e.path().extension() == ".yaml" &&
        ped::config::Document::load(e.path().string()).root()["rig"].string().rfind("soft_", 0) != 0)
      f.push_back(e.path().stem().string());
  std::sort(f.begin(), f.end());
  return f;
}

class RigRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(RigRegression, MatchesItsReference) {
  ASSERT_NO_THROW(tolerances()) << "tests/regression/tolerances.yaml";
  const std::string rel = "data/muscles/rigs/" + GetParam() + ".yaml";
  const ped::muscles::RigSpec spec = ped::muscles::load_rig((kSource / rel).string());
  const ped::muscles::RigResult r = ped::muscles::run_rig(spec);
  json q = {{"status", r.status}, {"q_peak", r.q_peak}};
  if (spec.kind == ped::muscles::RigKind::force_length) {
    ASSERT_FALSE(r.force_length.empty());
    const auto best = std::max_element(r.force_length.begin(), r.force_length.end(),
                                       [](const auto& a, const auto& b) { return a.f_active_rel < b.f_active_rel; });
    q["points"] = r.force_length.size();
    q["f_active_rel_peak"] = best->f_active_rel;
    q["l_ce_rel_at_active_peak"] = best->l_ce_rel;
    q["f_passive_rel_at_max_length"] = r.force_length.back().f_passive_rel;
  } else {
    q["f_mtc_peak_N"] = r.f_mtc_peak;
    q["v_ce_min_mps"] = r.v_ce_min;
    q["v_mtc_min_mps"] = r.v_mtc_min;
    q["l_mtc_final_m"] = r.l_mtc_final;
    if (!r.rows.empty()) q["f_mtc_final_N"] = r.rows.back().f_mtc;
  }
  if (!r.error.empty()) std::printf("rig-%s: %s: %s\n", GetParam().c_str(), r.status.c_str(), r.error.c_str());
  const json now = {{"case", "rig-" + GetParam()},
                    {"rig_file", rel},
                    {"rig", ped::muscles::to_string(spec.kind)},
                    {"note", "muscles::run_rig of the file as shipped (no overrides), no files written"},
                    {"quantities", q}};
  if (check_or_regenerate("rig-" + GetParam(), now)) GTEST_SKIP() << "references regenerated: review the diff before committing";
}

INSTANTIATE_TEST_SUITE_P(Rigs, RigRegression, ::testing::ValuesIn(rig_files()),
                         [](const auto& p) { return gtest_name(p.param); });

}  // namespace
