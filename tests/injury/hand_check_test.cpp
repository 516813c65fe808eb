// Done-when check of the injury issue: `pedimpact injury` on a CSV written in another tool's style gives the
// HIC15 of a hand calculation; and the bundled sample gives the values of an independent implementation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/command.h"
#include "tests/injury/cli_util.h"
#include "engine/core/config.h"
#include "injury/job.h"
#include "tests/test_tmpdir.h"

namespace ped::injury {
namespace {

using test::run_cli;

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// tests/injury/data/lsdyna_style_head.csv: an LS-PrePost-style curve export (';' separated, '#' comment lines,
// time in ms, acceleration in mm/ms^2, 10 kHz, values in %E with 7 digits). Head COG acceleration
// ax = 0.4707192, ay = 0, az = -0.6276256 mm/ms^2 from 5.0 to 25.0 ms inclusive, zero elsewhere (0 .. 40 ms).
//
// Hand calculation (no filter, the file is already filtered):
//   resultant = sqrt(0.4707192^2 + 0.6276256^2) = 0.784532 mm/ms^2 = 784.532 m/s^2 = 784.532/9.80665 = 80.000 g
//   HIC15: a window of 15 ms inside the 20 ms plateau has mean 80 g, so
//          HIC15 = 0.015 * 80^2.5 = 0.015 * 6400 * sqrt(80) = 0.015 * 57 243.340 = 858.650;
//          a window reaching into the 0.1 ms edge ramps has a lower mean, a shorter one a lower (t2 - t1).
//   HIC36: the whole plateau, [5, 25] ms: 0.020 * 57 243.340 = 1144.867 (adding the ramps, [4.9, 25.1] ms:
//          1.608^2.5 / 0.0202^1.5 = 1142.3, lower).
//   Peak resultant 80 g; 3 ms clip 80 g (the plateau lasts 20 ms).
// Tolerance: the 7-digit values represent 80 g to 1e-7 relative, so HIC to 2.5e-7; we allow 1e-6 relative.
TEST(HandCheck, LsDynaStyleCsvGivesTheHandCalculatedHic15) {
  const ped::test::TempDir tmp;
  const std::string out = tmp / "out";
  const std::string csv = std::string(PED_TEST_DATA_DIR) + "/lsdyna_style_head.csv";
  ASSERT_EQ(run_cli({"injury", csv, "--time", "Time", "--time-units", "ms", "--head",
                     "X-acceleration,Y-acceleration,Z-acceleration", "--units", "mmpms2", "--cfc", "none", "-o", out}),
            0);
  const auto j = read_json(out + "/injury.json");
  EXPECT_NEAR(j["hic15"].get<double>(), 858.650, 1e-6 * 858.650);
  EXPECT_NEAR(j["hic15_t2_s"].get<double>() - j["hic15_t1_s"].get<double>(), 0.015, 1e-9);
  EXPECT_GE(j["hic15_t1_s"].get<double>(), 0.005 - 1e-9);
  EXPECT_LE(j["hic15_t2_s"].get<double>(), 0.025 + 1e-9);
  EXPECT_NEAR(j["hic36"].get<double>(), 1144.867, 1e-6 * 1144.867);
  EXPECT_NEAR(j["hic36_t1_s"].get<double>(), 0.005, 1e-9);
  EXPECT_NEAR(j["hic36_t2_s"].get<double>(), 0.025, 1e-9);
  EXPECT_NEAR(j["head_acc_peak_g"].get<double>(), 80.0, 1e-5);
  EXPECT_NEAR(j["head_a3ms_g"].get<double>(), 80.0, 1e-5);
  EXPECT_EQ(j["samples"], 401);
  EXPECT_NEAR(j["sample_rate_hz"].get<double>(), 10000.0, 1e-6);
  EXPECT_EQ(j["time_unit"], "ms");
}

// data/samples/head_impact_sample.csv against data/samples/head_impact_sample.expected.yaml, written by
// data/samples/generate_head_impact_sample.py with a second, independent implementation (pure Python J211
// recurrence with the same end convention, brute-force HIC, bisection clip). Both compute in double
// precision from the same file values; we allow 1e-9 relative (the filter's rounding differs in order).
TEST(HandCheck, BundledSampleMatchesTheIndependentComputation) {
  const std::string samples = std::string(PED_SOURCE_DIR) + "/data/samples";
  auto doc = config::Document::load(samples + "/head_impact_sample.expected.yaml");
  const ped::test::TempDir tmp;
  for (const std::string label : {"cfc1000", "none"}) {
    auto e = doc.root()[label];
    const std::string out = tmp / ("out_" + label);
    std::vector<std::string> args{"injury", samples + "/head_impact_sample.csv", "--time", "t_s", "--head",
                                  "ax_mps2,ay_mps2,az_mps2", "-o", out};
    if (label == "none") args.insert(args.end(), {"--cfc", "none"});
    ASSERT_EQ(run_cli(args), 0);
    const auto j = read_json(out + "/injury.json");
    for (const char* k : {"hic15", "hic36", "head_acc_peak_g", "risk_ais3plus"}) {
      const double expected = e[k].number();
      EXPECT_NEAR(j[k].get<double>(), expected, 1e-9 * expected) << label << " " << k;
    }
    const double clip = e["head_a3ms_g"].number();
    EXPECT_NEAR(j["head_a3ms_g"].get<double>(), clip, 1e-7 * clip) << label;  // bisection to 1e-12 g vs exact sweep
    for (const char* k : {"hic15_t1_s", "hic15_t2_s", "hic36_t1_s", "hic36_t2_s"})
      EXPECT_NEAR(j[k].get<double>(), e[k].number(), 1e-9) << label << " " << k;
  }
  doc.finish();
}

}  // namespace
}  // namespace ped::injury
