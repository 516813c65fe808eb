#include "injury/job.h"

#include <fmt/format.h>
#include <spdlog/logger.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "engine/core/csv.h"
#include "engine/core/error.h"
#include "engine/core/output.h"
#include "engine/core/units.h"
#include "injury/bone.h"
#include "injury/cfc.h"
#include "injury/head.h"
#include "injury/head_risk.h"
#include "injury/isomme.h"

namespace ped::injury {

namespace fs = std::filesystem;

namespace {

// ---- units ------------------------------------------------------------------------------------------------

struct UnitDef {
  const char* token;
  double to_si;
};
struct UnitKind {
  const char* what;    // "acceleration"
  const char* option;  // "--units"
  std::vector<UnitDef> units;
};

const UnitKind& accel_kind() {
  static const UnitKind k{"acceleration", "--units", {{"mps2", 1.0}, {"g", units::g0}, {"mmpms2", units::mm_per_ms2}}};
  return k;
}
const UnitKind& force_kind() {
  static const UnitKind k{"force", "--force-units", {{"N", 1.0}, {"kN", 1e3}}};
  return k;
}
const UnitKind& moment_kind() {
  // LS-DYNA mm-ms-kg: force kN, moment kN*mm = N*m.
  static const UnitKind k{"moment", "--moment-units", {{"Nm", 1.0}, {"Nmm", 1e-3}, {"kNmm", 1.0}}};
  return k;
}

std::string alternatives(const UnitKind& k, const char* prefix, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < k.units.size(); ++i) s += (i == 0 ? "" : sep) + std::string(prefix) + k.units[i].token;
  return s;
}

std::string tokens(const UnitKind& k) {
  std::string s;
  for (std::size_t i = 0; i < k.units.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == k.units.size() ? " or " : ", ")) + std::string(k.units[i].token);
  return s;
}

const UnitDef* find_unit(const UnitKind& k, const std::string& token) {
  for (const auto& u : k.units)
    if (token == u.token) return &u;
  return nullptr;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Unit token from a CSV column suffix ("head_acc_x_mps2" -> "mps2"), "" if none.
std::string suffix_of(const std::string& name) {
  const auto p = name.rfind('_');
  return p == std::string::npos ? "" : name.substr(p + 1);
}

// Unit token from an ISO-MME "Unit" header, "" if not recognised.
std::string mme_unit_token(const std::string& unit) {
  std::string u;
  for (char c : unit)
    if (!std::isspace(static_cast<unsigned char>(c))) u += c;
  const std::string l = lower(u);
  if (l == "m/s**2" || l == "m/s^2" || l == "m/s2" || l == "m/(s**2)" || l == "m/(s^2)" || l == "m/s/s") return "mps2";
  if (l == "g" || l == "g0" || l == "gn") return "g";
  if (l == "mm/ms**2" || l == "mm/ms^2" || l == "mm/ms2") return "mmpms2";
  if (l == "n") return "N";
  if (l == "kn") return "kN";
  if (l == "nm" || l == "n*m" || l == "n.m" || l == "n-m") return "Nm";
  if (l == "nmm" || l == "n*mm" || l == "n.mm") return "Nmm";
  if (l == "knmm" || l == "kn*mm" || l == "kn.mm") return "kNmm";
  return "";
}

// ---- the input record -------------------------------------------------------------------------------------

struct Series {
  std::string name;       // as asked for
  std::string where;      // "file.csv column 'ax'" or "channel 10HEAD... (file)"
  std::vector<double> t;  // [s]
  std::vector<double> v;  // as written
  std::string hint;       // unit token from the suffix / header, "" if unknown
  std::string raw_unit;   // the header's unit text (ISO-MME)
  char filter_class = '?';
};

struct Record {
  std::string source;
  bool mme = false;
  csv::Table table;
  MmeTest test;
  std::vector<double> t_s;  // CSV time base [s]
  std::string time_column, time_unit;

  Series get(const std::string& name) const {
    Series s;
    s.name = name;
    if (!mme) {
      const auto& col = table.column(name);  // InputError listing the columns
      s.where = fmt::format("{} column '{}'", source, name);
      s.t = t_s;
      s.v = col;
      const std::string suf = suffix_of(name);
      if (find_unit(accel_kind(), suf) || find_unit(force_kind(), suf) || find_unit(moment_kind(), suf)) s.hint = suf;
      for (std::size_t k = 0; k < s.v.size(); ++k)
        check(std::isfinite(s.v[k]), "{}: data row {} (t = {:.9g} s) is not a finite number ({})", s.where, k + 1,
                t_s[k], s.v[k]);
      return s;
    }
    const MmeChannel& c = test.channel(name);
    s.where = fmt::format("channel {} ({})", c.code, c.file);
    s.t = c.time();
    s.v = c.values;
    s.hint = mme_unit_token(c.unit);
    s.raw_unit = c.unit;
    s.filter_class = c.filter_class();
    return s;
  }
};

std::vector<double> checked_time(const csv::Table& t, const std::string& col, double factor) {
  const auto& raw = t.column(col);
  std::vector<double> out(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    check(std::isfinite(raw[k]), "{}: column '{}': data row {} is not a finite number ({})", t.source, col, k + 1,
            raw[k]);
    out[k] = raw[k] * factor;
    if (k > 0)
      check(raw[k] > raw[k - 1],
              "{}: column '{}' must increase strictly (time); data row {} has {:.9g} after {:.9g} in data row {}",
              t.source, col, k + 1, raw[k], raw[k - 1], k);
  }
  return out;
}

Record load_record(const InjuryJob& job) {
  Record r;
  r.source = job.input;
  check(!job.input.empty(), "injury: no input file given (a CSV file or an ISO-MME test folder)");
  std::error_code ec;
  if (is_isomme_path(job.input)) {
    r.mme = true;
    r.test = read_isomme(job.input);
    r.source = r.test.mme_file;
    return r;
  }
  if (fs::is_directory(job.input, ec))
    throw InputError(fmt::format("{}: is a folder without a .mme file; expected a CSV file or an ISO-MME test folder",
                                 job.input));
  r.table = csv::read(job.input);
  check(r.table.rows() >= 2, "{}: need at least 2 data rows (samples), found {}", job.input, r.table.rows());

  // Time column and unit.
  if (!job.time_column.empty()) {
    r.time_column = job.time_column;
  } else {
    for (const char* c : {"t_s", "t_ms", "time_s", "time_ms"})
      if (r.table.has(c)) {
        r.time_column = c;
        break;
      }
    if (r.time_column.empty()) {
      std::string names;
      for (const auto& n : r.table.names) names += (names.empty() ? "" : ", ") + n;
      throw InputError(fmt::format("{}: no time column t_s, t_ms, time_s or time_ms; name it with --time (the columns "
                                   "are: {})",
                                   job.input, names));
    }
  }
  r.table.index(r.time_column);  // InputError listing the columns when absent
  const std::string suf = suffix_of(r.time_column);
  const std::string from_suffix = (suf == "s" || suf == "ms") ? suf : "";
  if (!job.time_units.empty()) {
    check(job.time_units == "s" || job.time_units == "ms", "--time-units: expected s or ms, got '{}'",
            job.time_units);
    check(from_suffix.empty() || from_suffix == job.time_units,
            "{}: time column '{}' says '{}' by its suffix but --time-units is '{}'", job.input, r.time_column,
            from_suffix, job.time_units);
    r.time_unit = job.time_units;
  } else {
    check(!from_suffix.empty(),
            "{}: cannot tell the unit of time column '{}': name it with the suffix _s or _ms (t_s, t_ms) or pass "
            "--time-units s|ms",
            job.input, r.time_column);
    r.time_unit = from_suffix;
  }
  r.t_s = checked_time(r.table, r.time_column, r.time_unit == "ms" ? units::ms : 1.0);
  return r;
}

// The unit of a group of series: the option if given (checked against recognisable suffixes), else the
// common suffix. Returns the SI factor and sets `token`.
double resolve_unit(const UnitKind& kind, const std::vector<Series>& cols, const std::string& given,
                    std::string& token) {
  if (!given.empty()) {
    const UnitDef* u = find_unit(kind, given);
    check(u != nullptr, "{}: unknown {} unit '{}'; expected {}", kind.option, kind.what, given, tokens(kind));
    for (const auto& c : cols)
      if (!c.hint.empty() && find_unit(kind, c.hint))
        check(c.hint == given, "{} is in '{}' by its {} but {} says '{}'", c.where, c.hint,
                c.raw_unit.empty() ? "name" : "Unit header", kind.option, given);
    token = given;
    return u->to_si;
  }
  std::string common;
  for (const auto& c : cols) {
    const UnitDef* u = c.hint.empty() ? nullptr : find_unit(kind, c.hint);
    if (!u) {
      if (!c.raw_unit.empty())
        throw InputError(fmt::format("{}: unit '{}' is not a known {} unit; pass {} {}", c.where, c.raw_unit,
                                     kind.what, kind.option, alternatives(kind, "", "|")));
      throw InputError(fmt::format("{}: cannot tell its {} unit; name the column with a unit suffix ({}) or pass {} {}",
                                   c.where, kind.what, alternatives(kind, "_", ", "), kind.option,
                                   alternatives(kind, "", "|")));
    }
    if (common.empty()) common = c.hint;
    check(c.hint == common, "{} is in '{}' but {} is in '{}'; give the {} channels in one unit", c.where, c.hint,
            cols.front().where, common, kind.what);
  }
  token = common;
  return find_unit(kind, common)->to_si;
}

std::vector<std::string> head_channel_names(const InjuryJob& job, const Record& r) {
  if (!job.head.empty()) return job.head;
  if (!r.mme) {
    // pedimpact's own naming (filtered.csv): head_acc_x_<unit>, head_acc_y_<unit>, head_acc_z_<unit>.
    std::vector<std::string> names;
    for (const char* axis : {"head_acc_x_", "head_acc_y_", "head_acc_z_"})
      for (const auto& n : r.table.names)
        if (n.rfind(axis, 0) == 0) {
          names.push_back(n);
          break;
        }
    return names.size() == 3 ? names : std::vector<std::string>{};
  }
  std::vector<std::string> names;
  for (const char axis : {'X', 'Y', 'Z'}) {
    const auto found = r.test.match(fmt::format("??HEAD??????AC{}?", axis));
    if (found.empty()) return {};
    if (found.size() > 1) {
      std::string list;
      for (const auto* c : found) list += (list.empty() ? "" : ", ") + c->code;
      throw InputError(fmt::format("{}: several head acceleration {} channels ({}); choose with --head X,Y,Z",
                                   r.source, axis, list));
    }
    names.push_back(found.front()->code);
  }
  return names;
}

// Checks that ISO-MME channels share one time base and returns it.
std::vector<double> common_time(const std::vector<Series>& s, const std::string& what) {
  for (std::size_t k = 1; k < s.size(); ++k) {
    const auto &a = s.front().t, &b = s[k].t;
    const bool same = a.size() == b.size() && !a.empty() && std::abs(a.front() - b.front()) <= 1e-9 &&
                      std::abs((a.back() - a.front()) - (b.back() - b.front())) <= 1e-9 * std::max(1.0, a.back());
    check(same, "{}: {} and {} have different time bases ({} samples from {:g} s vs {} samples from {:g} s)", what,
            s.front().where, s[k].where, a.size(), a.empty() ? 0.0 : a.front(), b.size(), b.empty() ? 0.0 : b.front());
  }
  return s.front().t;
}

CfcFilter filter_convention(const InjuryJob& job) {
  CfcFilter f;
  if (job.cfc_constant == "j211")
    f.constant = CfcConstant::sae_j211;
  else if (job.cfc_constant == "iso6487")
    f.constant = CfcConstant::iso_6487;
  else
    throw InputError(fmt::format("--cfc-constant: expected j211 or iso6487, got '{}'", job.cfc_constant));
  return f;
}

nlohmann::json num_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json cfc_json(double hz) {
  if (!(hz > 0)) return "none";
  return hz == std::round(hz) ? nlohmann::json(static_cast<long long>(hz)) : nlohmann::json(hz);
}

std::string cfc_text(double hz) { return hz > 0 ? fmt::format("CFC {:g}", hz) : "no filter"; }

struct BoneJob {
  std::string bone;
  std::vector<std::string> cols;
  std::string section;
};

}  // namespace

std::string default_injury_dir(const std::string& input) {
  fs::path p(input);
  while (!p.empty() && p.filename().empty()) p = p.parent_path();  // "TEST/" -> "TEST"
  return (fs::path("results") / ("injury-" + p.stem().string())).string();
}

namespace {

/// What the stages of run_injury() share.
struct Work {
  const InjuryJob& job;
  double head_cfc, bone_cfc;  ///< [Hz], 0 = not filtered
  CfcFilter convention;
  Record rec;
  std::vector<std::string> head_names;
  std::vector<BoneJob> bones;
  nlohmann::json res;                ///< injury.json
  std::vector<std::string> report;   ///< the lines printed on stdout
  std::vector<std::string> warnings;
  std::optional<HeadAssessment> head;
  std::vector<BoneAssessment> bone_results;
  std::vector<std::vector<double>> bone_loads;  ///< filtered N, My, Mz, T, M_res, strain per bone, for bone.csv
  std::vector<double> bone_t;
};

/// Stage 1: everything that can be wrong with the input is checked before anything is written.
Work check_job(const InjuryJob& job) {
  Work w{job, parse_cfc_class(job.cfc), parse_cfc_class(job.bone_cfc), filter_convention(job), {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  check(job.head.empty() || job.head.size() == 3 || job.head.size() == 1,
          "--head: expected 3 columns x,y,z (or 1 resultant), got {}", job.head.size());
  for (const auto* b : {&job.femur, &job.tibia})
    check(b->empty() || b->size() == 3 || b->size() == 4, "--{}: expected 3 or 4 columns N,My,Mz[,T], got {}",
            b == &job.femur ? "femur" : "tibia", b->size());
  if (job.fracture_strain)
    check(std::isfinite(*job.fracture_strain) && *job.fracture_strain > 0 && *job.fracture_strain < 0.5,
            "--fracture-strain: must be in (0, 0.5) (a strain, 0.015 = 1.5 %), got {:g}", *job.fracture_strain);

  w.rec = load_record(job);
  w.head_names = head_channel_names(job, w.rec);
  if (!job.femur.empty()) w.bones.push_back({"femur", job.femur, job.femur_section});
  if (!job.tibia.empty()) w.bones.push_back({"tibia", job.tibia, job.tibia_section});
  check(!w.head_names.empty() || !w.bones.empty(),
          "{}: nothing to compute: give the head acceleration channels with --head X,Y,Z (or section loads with --femur "
          "/ --tibia N,My,Mz)",
          w.rec.source);

  return w;
}

/// Stage 2: the input and the filter convention in injury.json.
void describe_input(Work& w) {
  const Record& rec = w.rec;
  nlohmann::json& res = w.res;
  const CfcFilter& convention = w.convention;
  res["input"] = rec.source;
  res["input_format"] = rec.mme ? "ISO-MME" : "CSV";
  if (!rec.mme) {
    res["time_column"] = rec.time_column;
    res["time_unit"] = rec.time_unit;
  }
  res["filter_convention"] = {
      {"standard", convention.constant == CfcConstant::sae_j211 ? "SAE J211/1 MAR95 Appendix C" : "ISO 6487:2015 Annex A"},
      {"design_factor", cfc_factor(convention.constant)},
      {"passes", "2-pole Butterworth forward then backward (4-pole, zero phase)"},
      {"padding", fmt::format("point reflection about each end sample, {:g} ms (capped at n-1 samples)",
                              convention.pad_s * 1e3)},
      {"initial_state", "steady state on the first sample of each pass"},
      {"min_rate_ratio", convention.min_rate_ratio},
      {"uniform_tolerance", convention.uniform_tolerance}};

}

/// Stage 3: HIC15/HIC36, peak, 3 ms clip and AIS risk of the head acceleration.
void head_stage(Work& w) {
  if (w.head_names.empty()) return;
  const InjuryJob& job = w.job;
  const Record& rec = w.rec;
  nlohmann::json& res = w.res;
  std::vector<std::string>& report = w.report;
  std::vector<std::string>& warnings = w.warnings;
  const std::vector<std::string>& head_names = w.head_names;
  const double head_cfc = w.head_cfc;
  const CfcFilter& convention = w.convention;
  std::optional<HeadAssessment>& head = w.head;
  std::string head_unit;
  std::vector<Series> cols;
  for (const auto& n : head_names) cols.push_back(rec.get(n));
  const double factor = resolve_unit(accel_kind(), cols, job.units, head_unit);
  HeadInput in;
  in.t_s = rec.mme ? common_time(cols, rec.source) : rec.t_s;
  for (auto& c : cols) {
    for (double& v : c.v) v *= factor;
    in.acc_mps2.push_back(std::move(c.v));
    if (rec.mme && head_cfc > 0 && isomme_filter_class_hz(c.filter_class) > 0)
      warnings.push_back(fmt::format("{} is marked as filtered (class letter '{}'); it was filtered again at CFC {:g}. "
                                     "Pass --cfc none to use it as it is",
                                     c.where, c.filter_class, head_cfc));
  }
  if (in.acc_mps2.size() == 1)
    warnings.push_back("head: a single resultant channel was given; SAE J211 filters the axes before the resultant, "
                       "so filtering the resultant is not equivalent");
  const auto curves = load_head_risk_curves(job.risk_file.empty() ? default_head_risk_file() : job.risk_file);
  const auto& curve = find_head_risk_curve(curves, job.risk_curve.empty() ? kDefaultHeadRiskCurve : job.risk_curve);
  HeadOptions opt;
  opt.cfc_hz = head_cfc;
  opt.filter = convention;
  head = assess_head(in, opt, curve);
  if (head->peak_g.value > 500.0)
    warnings.push_back(fmt::format("head: the peak resultant is {:.0f} g, implausible for a head impact; check the "
                                   "acceleration unit ({} was used)",
                                   head->peak_g.value, head_unit));

  const HeadAssessment& h = *head;
  auto win = [](const HicResult& r) {
    return std::pair{r.found ? nlohmann::json(r.t1_s) : nlohmann::json(nullptr),
                     r.found ? nlohmann::json(r.t2_s) : nlohmann::json(nullptr)};
  };
  res["head_channels"] = head_names;
  res["head_units"] = head_unit;
  res["hic15"] = h.hic15.value;
  std::tie(res["hic15_t1_s"], res["hic15_t2_s"]) = win(h.hic15);
  res["hic36"] = h.hic36.value;
  std::tie(res["hic36_t1_s"], res["hic36_t2_s"]) = win(h.hic36);
  res["head_acc_peak_g"] = h.peak_g.value;
  res["head_acc_peak_t_s"] = h.peak_g.t_s;
  res["head_a3ms_g"] = h.a3ms_g ? nlohmann::json(*h.a3ms_g) : nlohmann::json(nullptr);
  res["risk_ais2plus"] = h.risk.ais2plus;
  res["risk_ais3plus"] = h.risk.ais3plus;
  res["risk_ais4plus"] = h.risk.ais4plus;
  res["risk_curve"] = curve.name;
  res["risk_curve_source"] = curve.source;
  res["cfc"] = cfc_json(head_cfc);
  res["samples"] = h.samples;
  res["sample_rate_hz"] = h.sample_rate_hz;
  res["t_start_s"] = in.t_s.front();
  res["t_end_s"] = in.t_s.back();

  report.push_back(fmt::format("head: {} samples at {:.6g} Hz from {:.6g} to {:.6g} ms, {}", h.samples,
                               h.sample_rate_hz, in.t_s.front() * 1e3, in.t_s.back() * 1e3, cfc_text(head_cfc)));
  auto hic_line = [](const char* name, const HicResult& r) {
    return r.found ? fmt::format("  {} = {:.1f}   window [{:.2f}, {:.2f}] ms", name, r.value, r.t1_s * 1e3, r.t2_s * 1e3)
                   : fmt::format("  {} = 0 (no window with a positive mean)", name);
  };
  report.push_back(hic_line("HIC15", h.hic15));
  report.push_back(hic_line("HIC36", h.hic36));
  report.push_back(fmt::format("  peak resultant = {:.1f} g at {:.2f} ms; 3 ms clip = {}", h.peak_g.value,
                               h.peak_g.t_s * 1e3,
                               h.a3ms_g ? fmt::format("{:.1f} g", *h.a3ms_g) : std::string("n/a (record < 3 ms)")));
  report.push_back(fmt::format("  risk from HIC15 ({}): AIS2+ {:.1f} %, AIS3+ {:.1f} %, AIS4+ {:.1f} %", curve.name,
                               100 * h.risk.ais2plus, 100 * h.risk.ais3plus, 100 * h.risk.ais4plus));
}

/// Stage 4: section loads, strain and fracture of each long bone given.
void bone_stage(Work& w) {
  if (w.bones.empty()) return;
  const InjuryJob& job = w.job;
  const Record& rec = w.rec;
  nlohmann::json& res = w.res;
  std::vector<std::string>& report = w.report;
  const double bone_cfc = w.bone_cfc;
  const CfcFilter& convention = w.convention;
  std::vector<BoneAssessment>& bone_results = w.bone_results;
  std::vector<std::vector<double>>& bone_loads = w.bone_loads;
  std::vector<double>& bone_t = w.bone_t;
  const BoneData data = load_bone_data(job.bone_file.empty() ? default_bone_file() : job.bone_file);
  const InjuryTolerances tol = load_tolerances(job.tolerance_file.empty() ? default_tolerances_file() : job.tolerance_file);
  const double eps_limit = job.fracture_strain.value_or(tol.fracture_strain);
  const std::string eps_source = job.fracture_strain ? "--fracture-strain" : tol.fracture_strain_source;
  nlohmann::json bj;
  for (const auto& b : w.bones) {
    const BoneSection& sec = data.section(b.section);
    const BoneMaterial& mat = data.material(sec.material);
    std::vector<Series> cols;
    for (const auto& n : b.cols) cols.push_back(rec.get(n));
    std::vector<Series> force{cols[0]}, moments(cols.begin() + 1, cols.end());
    std::string ftok, mtok;
    const double ff = resolve_unit(force_kind(), force, job.force_units, ftok);
    const double mf = resolve_unit(moment_kind(), moments, job.moment_units, mtok);
    const std::vector<double> t = rec.mme ? common_time(cols, rec.source) : rec.t_s;
    SectionHistory hist;
    hist.t_s = t;
    std::vector<std::vector<double>> ch(cols.size());
    double dt = 0;
    if (bone_cfc > 0) {
      CfcFilter f = convention;
      f.cfc_hz = bone_cfc;
      dt = uniform_interval(t, f.uniform_tolerance, fmt::format("{} section loads", b.bone));
      for (std::size_t c = 0; c < cols.size(); ++c) {
        std::vector<double> v = cols[c].v;
        for (double& x : v) x *= (c == 0 ? ff : mf);
        ch[c] = cfc_filter(v, dt, f, cols[c].where);
      }
    } else {
      for (std::size_t c = 0; c < cols.size(); ++c) {
        ch[c] = cols[c].v;
        for (double& x : ch[c]) x *= (c == 0 ? ff : mf);
      }
    }
    hist.n_n = ch[0];
    hist.my_nm = ch[1];
    hist.mz_nm = ch[2];
    if (ch.size() == 4) hist.t_nm = ch[3];
    double tol_m = 0;
    std::string tol_src;
    if (!sec.tolerance.empty()) {
      const auto& bt = tol.bending_for(sec.tolerance);
      tol_m = bt.moment_nm;
      tol_src = bt.source;
    }
    BoneAssessment a = assess_bone(b.bone, sec, mat, hist, eps_limit, tol_m, tol_src);
    nlohmann::json o;
    o["columns"] = b.cols;
    o["force_units"] = ftok;
    o["moment_units"] = mtok;
    o["cfc"] = cfc_json(bone_cfc);
    o["section"] = sec.name;
    o["section_status"] = sec.status;
    o["section_source"] = sec.source;
    o["area_mm2"] = sec.area_m2 * 1e6;
    o["Iy_mm4"] = sec.iy_m4 * 1e12;
    o["Iz_mm4"] = sec.iz_m4 * 1e12;
    o["J_mm4"] = sec.j_m4 * 1e12;
    o["material"] = mat.name;
    o["youngs_modulus_GPa"] = mat.youngs_modulus_pa * 1e-9;
    o["poisson_ratio"] = mat.poisson_ratio;
    o["material_source"] = mat.source;
    o["max_principal_strain"] = a.peak_strain;
    o["max_principal_strain_t_s"] = a.peak_strain_t_s;
    o["max_principal_strain_theta_deg"] = a.peak_strain_theta_rad * 180.0 / std::numbers::pi;
    o["axial_strain_max"] = a.peak_axial_strain;
    o["axial_strain_min"] = a.min_axial_strain;
    o["moment_peak_Nm"] = a.peak_moment_nm;
    o["moment_peak_t_s"] = a.peak_moment_t_s;
    o["axial_force_peak_N"] = a.peak_axial_force_n;
    o["tolerance_Nm"] = num_or_null(tol_m > 0 ? tol_m : NAN);
    o["tolerance_source"] = tol_src;
    o["moment_ratio"] = num_or_null(tol_m > 0 ? a.moment_ratio : NAN);
    o["fracture_strain"] = eps_limit;
    o["fracture_strain_source"] = eps_source;
    o["fracture"] = a.fracture;
    bj[b.bone] = o;
    report.push_back(fmt::format("{} ({}, {}): max principal strain {:.3f} % at {:.2f} ms; {} (threshold {:.2f} %)",
                                 b.bone, sec.name, cfc_text(bone_cfc), 100 * a.peak_strain, a.peak_strain_t_s * 1e3,
                                 a.fracture ? "FRACTURE predicted" : "no fracture", 100 * eps_limit));
    if (tol_m > 0)
      report.push_back(fmt::format("  peak bending moment {:.1f} N*m at {:.2f} ms = {:.2f} x tolerance {:g} N*m",
                                   a.peak_moment_nm, a.peak_moment_t_s * 1e3, a.moment_ratio, tol_m));
    if (bone_t.empty()) bone_t = t;
    if (bone_t.size() == t.size()) {
      for (auto& c : ch) bone_loads.push_back(c);
      if (ch.size() == 3) bone_loads.push_back(std::vector<double>(t.size(), 0.0));
      bone_loads.push_back(a.moment_t);
      bone_loads.push_back(a.strain_t);
    }
    bone_results.push_back(std::move(a));
  }
  res["bones"] = bj;
}

/// Stage 5: the run directory: summary.json, injury.json, filtered.csv, bone.csv.
InjuryRun write_outputs(Work& w) {
  const InjuryJob& job = w.job;
  const Record& rec = w.rec;
  nlohmann::json& res = w.res;
  std::vector<std::string>& report = w.report;
  std::vector<std::string>& warnings = w.warnings;
  const std::vector<std::string>& head_names = w.head_names;
  const std::optional<HeadAssessment>& head = w.head;
  const std::vector<BoneAssessment>& bone_results = w.bone_results;
  const std::vector<std::vector<double>>& bone_loads = w.bone_loads;
  const std::vector<double>& bone_t = w.bone_t;
  // ---- outputs ----
  InjuryRun run;
  run.dir = job.out_dir.empty() ? default_injury_dir(job.input) : job.out_dir;
  std::vector<std::string> files{"injury.json"};
  output::run_in_directory(run.dir, "injury", [&](output::RunDirectory& dir) {
    dir.log().info("input {} ({})", rec.source, rec.mme ? "ISO-MME" : "CSV");
    for (const auto& msg : warnings) dir.log().warn("{}", msg);
    for (const auto& l : report) dir.log().info("{}", l);
    auto& sum = dir.summary();
    sum["input"] = rec.source;
    nlohmann::json headline;
    for (const char* k : {"hic15", "hic15_t1_s", "hic15_t2_s", "hic36", "hic36_t1_s", "hic36_t2_s", "head_acc_peak_g",
                          "head_a3ms_g", "risk_ais2plus", "risk_ais3plus", "risk_ais4plus", "risk_curve", "cfc", "samples",
                          "sample_rate_hz"})
      if (res.contains(k)) headline[k] = res[k];
    for (const auto& a : bone_results) {
      headline[a.bone + "_max_principal_strain"] = a.peak_strain;
      headline[a.bone + "_moment_peak_Nm"] = a.peak_moment_nm;
      headline[a.bone + "_fracture"] = a.fracture;
    }
    sum["results"] = headline;
    if (!warnings.empty()) sum["warnings"] = warnings;
    dir.checkpoint();

    output::write_json_atomic(dir.path("injury.json"), res);
    if (head) {
      std::vector<std::string> names{"t_s"};
      std::vector<std::vector<double>> data{rec.mme ? common_time({rec.get(head_names[0])}, rec.source) : rec.t_s};
      if (head->filtered_mps2.size() == 3) {
        names.insert(names.end(), {"head_acc_x_mps2", "head_acc_y_mps2", "head_acc_z_mps2"});
      } else {
        names.push_back("head_acc_input_res_mps2");
      }
      for (const auto& c : head->filtered_mps2) data.push_back(c);
      names.push_back("head_acc_res_g");
      data.push_back(head->resultant_g);
      csv::write(dir.path("filtered.csv"), names, data);
      files.push_back("filtered.csv");
    }
    if (!bone_results.empty() && !bone_loads.empty()) {
      std::vector<std::string> names{"t_s"};
      for (const auto& a : bone_results)
        for (const char* q : {"N_N", "My_Nm", "Mz_Nm", "T_Nm", "M_res_Nm", "max_principal_strain"})
          names.push_back(a.bone + "_" + q);
      if (names.size() == bone_loads.size() + 1) {
        std::vector<std::vector<double>> data{bone_t};
        data.insert(data.end(), bone_loads.begin(), bone_loads.end());
        csv::write(dir.path("bone.csv"), names, data);
        files.push_back("bone.csv");
      }
    }
    return std::string();  // normal termination
  });
  files.insert(files.end(), {"summary.json", "run.log"});
  std::string flist;
  for (const auto& f : files) flist += (flist.empty() ? "" : ", ") + f;
  for (const auto& msg : warnings) report.push_back("warning: " + msg);
  report.push_back(fmt::format("results in {}/ ({})", run.dir, flist));
  run.results = std::move(res);
  run.report = std::move(report);
  return run;
}

}  // namespace

InjuryRun run_injury(const InjuryJob& job) {
  Work w = check_job(job);
  describe_input(w);
  head_stage(w);
  bone_stage(w);
  if (!w.warnings.empty()) w.res["warnings"] = w.warnings;
  return write_outputs(w);
}

}  // namespace ped::injury
