// CLI-level tests of the `pedimpact injury` command: the library function behind it (run_injury) and the
// option parsing of apps/cmd_injury.cpp (compiled into this test), with the messages of every bad input.
#include "injury/job.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/command.h"
#include "tests/injury/cli_util.h"
#include "engine/core/csv.h"
#include "engine/core/error.h"
#include "engine/core/units.h"
#include "tests/injury/isomme_writer.h"
#include "tests/injury/pulses.h"
#include "tests/test_tmpdir.h"

namespace ped::injury {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// 60 ms at 10 kHz: a 100 g, 10 ms half-sine from 20 ms, split over x and z.
std::string pulse_csv(const std::string& dir, const std::string& unit = "g") {
  std::string s = fmt::format("t_s,ax_{0},ay_{0},az_{0}\n", unit);
  const double f = unit == "g" ? 1.0 : (unit == "mps2" ? units::g0 : units::g0 / 1000.0);
  for (int k = 0; k <= 600; ++k) {
    const double t = k * 1e-4, a = testing::half_sine(t - 0.02, 100, 0.010);
    s += fmt::format("{:.4f},{:.9g},{:.9g},{:.9g}\n", t, 0.6 * a * f, 0.0, -0.8 * a * f);
  }
  return write(dir + "/pulse.csv", s);
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

InjuryJob job_for(const std::string& input, const std::string& out) {
  InjuryJob j;
  j.input = input;
  j.out_dir = out;
  j.head = {"ax_g", "ay_g", "az_g"};
  return j;
}

TEST(InjuryJob, WritesResultsFilteredChannelsAndSummary) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  const InjuryRun run = run_injury(job_for(pulse_csv(d), d + "/out"));
  const auto j = read_json(d + "/out/injury.json");
  for (const char* k : {"hic15", "hic15_t1_s", "hic15_t2_s", "hic36", "hic36_t1_s", "hic36_t2_s", "head_acc_peak_g",
                        "head_a3ms_g", "risk_ais2plus", "risk_ais3plus", "risk_ais4plus", "risk_curve", "cfc", "samples",
                        "sample_rate_hz"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["hic15"].get<double>(), 414.47, 0.002 * 414.47);  // CFC 1000 barely touches a 10 ms pulse
  EXPECT_EQ(j["cfc"], 1000);
  EXPECT_EQ(j["samples"], 601);
  EXPECT_NEAR(j["sample_rate_hz"].get<double>(), 1e4, 1e-6);
  EXPECT_EQ(j["risk_curve"], "nhtsa-lognormal");
  EXPECT_EQ(j, run.results);

  const csv::Table f = csv::read(d + "/out/filtered.csv");
  EXPECT_EQ(f.names, (std::vector<std::string>{"t_s", "head_acc_x_mps2", "head_acc_y_mps2", "head_acc_z_mps2",
                                               "head_acc_res_g"}));
  EXPECT_EQ(f.rows(), 601u);
  EXPECT_NEAR(f.column("head_acc_x_mps2")[250], 0.6 * 100 * units::g0, 0.5);  // filtered, in m/s^2

  const auto sum = read_json(d + "/out/summary.json");
  EXPECT_EQ(sum["status"], "normal termination");
  EXPECT_EQ(sum["command"], "injury");
  EXPECT_EQ(sum["results"]["hic15"], j["hic15"]);
  EXPECT_TRUE(fs::exists(d + "/out/run.log"));

  ASSERT_GE(run.report.size(), 5u);
  EXPECT_THAT(run.report[1], HasSubstr("HIC15 = 414."));
  EXPECT_THAT(run.report.back(), HasSubstr("results in " + d + "/out/ (injury.json, filtered.csv, summary.json, run.log)"));
}

TEST(InjuryJob, UnitsFromSuffixesAndOptions) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  InjuryJob g = job_for(pulse_csv(d, "g"), d + "/g");
  g.cfc = "none";
  const double ref = run_injury(g).results["hic15"];
  EXPECT_NEAR(ref, 414.4651, 1e-3);  // on-grid half-sine, injury-metrics.md 1.3
  for (const std::string u : {"mps2", "mmpms2"}) {
    const std::string dd = tmp / ("units_" + u);
    fs::create_directories(dd);
    InjuryJob j = job_for(pulse_csv(dd, u), dd + "/out");
    j.head = {"ax_" + u, "ay_" + u, "az_" + u};
    j.cfc = "none";
    EXPECT_NEAR(run_injury(j).results["hic15"].get<double>(), ref, 1e-6 * ref) << u;
    j.units = u;  // agreeing option
    EXPECT_NEAR(run_injury(j).results["hic15"].get<double>(), ref, 1e-6 * ref) << u;
  }
}

// filtered.csv feeds back in (its columns are found without --head) and, unfiltered, gives the same HIC.
TEST(InjuryJob, ReadsItsOwnFilteredCsv) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  const InjuryRun first = run_injury(job_for(pulse_csv(d), d + "/a"));
  InjuryJob j;
  j.input = d + "/a/filtered.csv";
  j.out_dir = d + "/b";
  j.cfc = "none";
  const InjuryRun second = run_injury(j);
  EXPECT_EQ(second.results["head_channels"],
            (std::vector<std::string>{"head_acc_x_mps2", "head_acc_y_mps2", "head_acc_z_mps2"}));
  EXPECT_NEAR(second.results["hic15"].get<double>(), first.results["hic15"].get<double>(), 1e-8 * 414);
}

// A unit mix-up (mm/ms^2 data declared as m/s^2 would be 1000 x too small; here m/s^2 data read as g) is
// flagged, not silently reported.
TEST(InjuryJob, WarnsAboutAnImplausiblePeak) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  InjuryJob j = job_for(pulse_csv(d, "mps2"), d + "/out");
  j.head = {"ax_mps2", "ay_mps2", "az_mps2"};
  j.units = "g";
  EXPECT_THROW(run_injury(j), InputError);  // the suffix says otherwise
  const std::string p = d + "/nosuffix.csv";
  {
    std::ifstream in(d + "/pulse.csv");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(0, text.find('\n'), "t_s,ax,ay,az");
    write(p, text);
  }
  j.input = p;
  j.head = {"ax", "ay", "az"};
  const InjuryRun run = run_injury(j);
  ASSERT_TRUE(run.results.contains("warnings"));
  EXPECT_THAT(run.results["warnings"][0].get<std::string>(),
              HasSubstr("head: the peak resultant is 981 g, implausible for a head impact; check the acceleration unit "
                        "(g was used)"));
  EXPECT_THAT(run.report[run.report.size() - 2], HasSubstr("warning: head: the peak resultant is 981 g"));
}

// ---- bad inputs: one clear message each, and no run directory ----

class InjuryJobErrors : public ::testing::Test {
 protected:
  void expect_error(const InjuryJob& j, const std::string& text) {
    EXPECT_THAT([&] { run_injury(j); }, ThrowsMessage<InputError>(HasSubstr(text)));
    EXPECT_FALSE(fs::exists(j.out_dir)) << "a failed input must not leave a run directory";
  }
  const ped::test::TempDir tmp_;
  const std::string d = tmp_.str();
};

TEST_F(InjuryJobErrors, MissingFile) {
  expect_error(job_for(d + "/nope.csv", d + "/out"), d + "/nope.csv: cannot open the file");
}

TEST_F(InjuryJobErrors, MissingColumnListsTheColumns) {
  InjuryJob j = job_for(pulse_csv(d), d + "/out");
  j.head = {"ax_g", "ay_g", "aZ_g"};
  expect_error(j, "pulse.csv: no column 'aZ_g' (the columns are: t_s, ax_g, ay_g, az_g)");
}

TEST_F(InjuryJobErrors, NonNumericCellNamesFileLineColumn) {
  const std::string p = write(d + "/bad.csv", "t_s,ax_g,ay_g,az_g\n0,1,2,3\n0.0001,1,x2,3\n");
  expect_error(job_for(p, d + "/out"), "bad.csv:3:10: column 'ay_g': expected a number, found 'x2'");
}

TEST_F(InjuryJobErrors, NonMonotonicTime) {
  const std::string p = write(d + "/t.csv", "t_s,ax_g,ay_g,az_g\n0,1,2,3\n0.0002,1,2,3\n0.0001,1,2,3\n");
  expect_error(job_for(p, d + "/out"),
               "column 't_s' must increase strictly (time); data row 3 has 0.0001 after 0.0002 in data row 2");
}

TEST_F(InjuryJobErrors, TooFewSamples) {
  const std::string p = write(d + "/one.csv", "t_s,ax_g,ay_g,az_g\n0,1,2,3\n");
  expect_error(job_for(p, d + "/out"), "one.csv: need at least 2 data rows (samples), found 1");
}

TEST_F(InjuryJobErrors, UnknownUnit) {
  InjuryJob j = job_for(pulse_csv(d), d + "/out");
  j.units = "ftps2";
  expect_error(j, "--units: unknown acceleration unit 'ftps2'; expected mps2, g or mmpms2");
}

TEST_F(InjuryJobErrors, UnitUnknownFromTheColumns) {
  const std::string p = write(d + "/nounit.csv", "t_s,ax,ay,az\n0,1,2,3\n0.0001,1,2,3\n");
  InjuryJob j = job_for(p, d + "/out");
  j.head = {"ax", "ay", "az"};
  expect_error(j, "column 'ax': cannot tell its acceleration unit; name the column with a unit suffix (_mps2, _g, "
                  "_mmpms2) or pass --units mps2|g|mmpms2");
}

TEST_F(InjuryJobErrors, UnitOptionContradictsTheColumn) {
  InjuryJob j = job_for(pulse_csv(d), d + "/out");
  j.units = "mps2";
  expect_error(j, "column 'ax_g' is in 'g' by its name but --units says 'mps2'");
}

TEST_F(InjuryJobErrors, TimeUnitUnknown) {
  const std::string p = write(d + "/time.csv", "Time,ax_g,ay_g,az_g\n0,1,2,3\n0.1,1,2,3\n");
  InjuryJob j = job_for(p, d + "/out");
  j.time_column = "Time";
  expect_error(j, "cannot tell the unit of time column 'Time': name it with the suffix _s or _ms (t_s, t_ms) or pass "
                  "--time-units s|ms");
  j.time_units = "min";
  expect_error(j, "--time-units: expected s or ms, got 'min'");
}

TEST_F(InjuryJobErrors, NoTimeColumn) {
  const std::string p = write(d + "/notime.csv", "x,ax_g,ay_g,az_g\n0,1,2,3\n0.1,1,2,3\n");
  expect_error(job_for(p, d + "/out"), "no time column t_s, t_ms, time_s or time_ms; name it with --time (the columns are: "
                                       "x, ax_g, ay_g, az_g)");
}

TEST_F(InjuryJobErrors, BadFilterClass) {
  InjuryJob j = job_for(pulse_csv(d), d + "/out");
  j.cfc = "2000";
  expect_error(j, "--cfc: expected one of 1000, 600, 180, 60 or none (SAE J211/1 classes), got '2000'");
}

TEST_F(InjuryJobErrors, SampleRateTooLowForTheClass) {
  std::string s = "t_ms,ax_g,ay_g,az_g\n";
  for (int k = 0; k < 100; ++k) s += fmt::format("{},1,0,0\n", 0.2 * k);  // 5 kHz
  InjuryJob j = job_for(write(d + "/slow.csv", s), d + "/out");
  expect_error(j, "head acceleration x: sample rate 5000 Hz is too low for CFC 1000: SAE J211/1 asks for at least 10 x "
                  "CFC = 10000 Hz. Use a lower class, or pass --cfc none if the channel is already filtered");
}

TEST_F(InjuryJobErrors, NonUniformSamplingNeedsResampling) {
  std::string s = "t_s,ax_g,ay_g,az_g\n";
  double t = 0;
  for (int k = 0; k < 300; ++k) {
    s += fmt::format("{:.6f},1,0,0\n", t);
    t += (k % 2 ? 1e-4 : 0.5e-4);  // alternating steps: variable-step solver output
  }
  InjuryJob j = job_for(write(d + "/var.csv", s), d + "/out");
  expect_error(j, "head channels: CFC filtering needs uniform sampling");
  j.cfc = "none";  // HIC itself works on the actual time stamps
  EXPECT_NO_THROW(run_injury(j));
}

TEST_F(InjuryJobErrors, NothingToCompute) {
  InjuryJob j = job_for(pulse_csv(d), d + "/out");
  j.head.clear();
  expect_error(j, "nothing to compute: give the head acceleration channels with --head X,Y,Z");
  j.head = {"ax_g", "ay_g"};
  expect_error(j, "--head: expected 3 columns x,y,z (or 1 resultant), got 2");
}

TEST_F(InjuryJobErrors, UnknownRiskCurveAndSection) {
  InjuryJob j = job_for(pulse_csv(d), d + "/out");
  j.risk_curve = "nhtsa";
  expect_error(j, "head risk curve 'nhtsa' is not defined (the curves are: nhtsa-lognormal, prasad-mertz-logistic)");
  j.risk_curve.clear();
  j.femur = {"ax_g", "ay_g", "az_g"};
  j.femur_section = "pelvis";
  expect_error(j, "bone section 'pelvis' is not defined (the sections are: am50_femur_midshaft, am50_tibia_midshaft)");
  j.femur_section = "am50_femur_midshaft";
  expect_error(j, "column 'ax_g': cannot tell its force unit; name the column with a unit suffix (_N, _kN) or pass "
                  "--force-units N|kN");
  j.force_units = "lbf";
  expect_error(j, "--force-units: unknown force unit 'lbf'; expected N or kN");
}

TEST_F(InjuryJobErrors, NonFiniteValue) {
  const std::string p = write(d + "/nan.csv", "t_s,ax_g,ay_g,az_g\n0,1,2,3\n0.0001,1,nan,3\n");
  expect_error(job_for(p, d + "/out"), "nan.csv column 'ay_g': data row 2 (t = 0.0001 s) is not a finite number (nan)");
}

// ---- femur and tibia section loads ----

TEST(InjuryJob, FemurAndTibiaStrain) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  std::string s = "t_ms,femur_N_kN,femur_My_kNmm,femur_Mz_kNmm,tibia_N_kN,tibia_My_kNmm,tibia_Mz_kNmm,tibia_T_kNmm\n";
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.1 * k;  // ms, 10 kHz
    const double m = 300 * std::sin(std::numbers::pi * t / 40.0);  // femur up to 300 N*m (kN*mm = N*m)
    s += fmt::format("{:.1f},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", t, -1.0, 0.0, m, -0.5, 2 * m, 0.0, 0.02);
  }
  InjuryJob j;
  j.input = write(d + "/secforc.csv", s);
  j.out_dir = d + "/out";
  j.femur = {"femur_N_kN", "femur_My_kNmm", "femur_Mz_kNmm"};
  j.tibia = {"tibia_N_kN", "tibia_My_kNmm", "tibia_Mz_kNmm", "tibia_T_kNmm"};
  const InjuryRun run = run_injury(j);
  const auto& f = run.results["bones"]["femur"];
  // Femur tube, E 16.384 GPa: -1 kN/(E A) + 300 N*m c/(E I) = -1.3216e-4 + 9.0627e-3 = 8.9305e-3 (CFC 600 on a
  // 40 ms sine changes the peak by < 1e-4).
  EXPECT_NEAR(f["max_principal_strain"].get<double>(), 8.9305e-3, 2e-6);
  EXPECT_NEAR(f["moment_peak_Nm"].get<double>(), 300, 0.05);
  EXPECT_NEAR(f["moment_ratio"].get<double>(), 300.0 / 382.0, 2e-4);
  EXPECT_EQ(f["fracture"], false);
  EXPECT_EQ(f["section"], "am50_femur_midshaft");
  EXPECT_EQ(f["cfc"], 600);
  EXPECT_EQ(f["force_units"], "kN");
  EXPECT_EQ(f["moment_units"], "kNmm");
  const auto& tb = run.results["bones"]["tibia"];
  EXPECT_NEAR(tb["tolerance_Nm"].get<double>(), 291, 1e-12);
  EXPECT_GT(tb["max_principal_strain"].get<double>(), 0.015);  // 600 N*m on the tibia tube: about 2 %
  EXPECT_EQ(tb["fracture"], true);
  EXPECT_FALSE(run.results.contains("hic15"));
  const csv::Table b = csv::read(d + "/out/bone.csv");
  EXPECT_EQ(b.names.size(), 13u);
  EXPECT_EQ(b.names[6], "femur_max_principal_strain");

  j.fracture_strain = 0.05;
  EXPECT_EQ(run_injury(j).results["bones"]["tibia"]["fracture"], false);
  j.femur = {"femur_N_kN", "femur_My_kNmm"};
  EXPECT_THAT([&] { run_injury(j); }, ThrowsMessage<InputError>(HasSubstr("--femur: expected 3 or 4 columns N,My,Mz[,T], got 2")));
}

// ---- ISO-MME input ----

TEST(InjuryJob, IsoMmeFolderWithAutomaticHeadChannels) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  std::vector<double> x, y, z;
  for (int k = 0; k <= 600; ++k) {
    const double a = testing::half_sine(k * 1e-4 - 0.02, 100, 0.010) * units::g0;
    x.push_back(0.6 * a);
    y.push_back(0.0);
    z.push_back(0.8 * a);
  }
  const std::string dir = testing::write_isomme(d, "PED01",
                                                {{"10HEAD0000PAACX0", "Head X", "m/s**2", 1e-4, 0, x},
                                                 {"10HEAD0000PAACY0", "Head Y", "m/s**2", 1e-4, 0, y},
                                                 {"10HEAD0000PAACZ0", "Head Z", "m/s**2", 1e-4, 0, z},
                                                 {"10VEHC000000FOR0", "contact", "N", 1e-4, 0, y}});
  InjuryJob j;
  j.input = dir;
  j.out_dir = d + "/out";
  j.cfc = "none";
  const InjuryRun run = run_injury(j);
  EXPECT_EQ(run.results["input_format"], "ISO-MME");
  EXPECT_EQ(run.results["head_channels"], (std::vector<std::string>{"10HEAD0000PAACX0", "10HEAD0000PAACY0", "10HEAD0000PAACZ0"}));
  EXPECT_NEAR(run.results["hic15"].get<double>(), 414.4651, 2e-3);  // values written with 7 digits
  EXPECT_EQ(default_injury_dir(dir + "/"), "results/injury-PED01");
}

// ---- the command line (apps/cmd_injury.cpp) ----

using test::run_cli;

TEST(InjuryCli, ParsesOptionsAndRuns) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  const std::string csv = pulse_csv(d);
  EXPECT_EQ(run_cli({"injury", csv, "--time", "t_s", "--head", "ax_g,ay_g,az_g", "--cfc", "none", "--risk-curve",
                     "prasad-mertz-logistic", "-o", d + "/out"}),
            0);
  const auto j = read_json(d + "/out/injury.json");
  EXPECT_NEAR(j["hic15"].get<double>(), 414.4651, 1e-3);
  EXPECT_EQ(j["cfc"], "none");
  EXPECT_EQ(j["risk_curve"], "prasad-mertz-logistic");
  EXPECT_THAT([&] { run_cli({"injury", csv, "--head", "ax_g,ay_g,az_g", "--units", "furlong", "-o", d + "/o2"}); },
              ThrowsMessage<InputError>(HasSubstr("--units: unknown acceleration unit 'furlong'")));
  // A column list before the positional input does not swallow it.
  EXPECT_EQ(run_cli({"injury", "--head", "ax_g,ay_g,az_g", csv, "-o", d + "/o3"}), 0);
  EXPECT_TRUE(fs::exists(d + "/o3/injury.json"));
  EXPECT_THROW(run_cli({"injury"}), CLI::RequiredError);  // main.cpp prints it and exits 2
}

TEST(InjuryCli, FractureStrainOption) {
  const ped::test::TempDir tmp;
  const std::string d = tmp.str();
  std::string s = "t_s,N_N,My_Nm,Mz_Nm\n";
  for (int k = 0; k <= 100; ++k) s += fmt::format("{:.4f},0,{},0\n", k * 1e-4, 200.0);
  write(d + "/b.csv", s);
  EXPECT_EQ(run_cli({"injury", d + "/b.csv", "--femur", "N_N,My_Nm,Mz_Nm", "--fracture-strain", "0.005", "--bone-cfc",
                     "none", "-o", d + "/out"}),
            0);
  const auto j = read_json(d + "/out/injury.json");
  EXPECT_EQ(j["bones"]["femur"]["fracture_strain"], 0.005);
  EXPECT_EQ(j["bones"]["femur"]["fracture"], true);  // 200 N*m -> 0.604 %
}

}  // namespace
}  // namespace ped::injury
