// End-to-end tests of the real `pedimpact` executable (PED_EXE, built from apps/): exit codes 0 / 2, the exact
// messages of bad input, and what each command writes (README "The command line"). Each case runs the program
// through the shell in a directory of its own, with stdout and stderr captured to files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "tests/test_tmpdir.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSource = PED_SOURCE_DIR;

struct Result {
  int code = -1;    ///< the exit code, or -1 if the program did not exit normally
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// Runs `pedimpact args...` with `cwd` as its working directory; stdout and stderr go to files in `tmp`.
Result pedimpact(const ped::test::TempDir& tmp, const std::string& cwd, std::initializer_list<std::string> args) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "literal" + std::string&&.
  const std::string out = tmp / "stdout.txt", err = tmp / "stderr.txt";
  std::string cmd = "cd ";
  cmd += quoted(cwd);
  cmd += " && ";
  cmd += quoted(PED_EXE);
  for (const auto& a : args) {
    cmd += ' ';
    cmd += quoted(a);
  }
  cmd += " >";
  cmd += quoted(out);
  cmd += " 2>";
  cmd += quoted(err);
  cmd += " </dev/null";
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// A fresh, empty working directory inside `tmp` (the capture files stay outside it).
std::string workdir(const ped::test::TempDir& tmp) {
  const std::string d = tmp / "cwd";
  fs::create_directories(d);
  return d;
}

bool is_empty_dir(const std::string& d) { return fs::is_directory(d) && fs::is_empty(d); }

TEST(Pedimpact, HelpListsEverySubcommand) {
  const ped::test::TempDir tmp;
  const Result r = pedimpact(tmp, workdir(tmp), {"--help"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Usage: pedimpact [OPTIONS] SUBCOMMAND\n"));
  EXPECT_THAT(r.out, HasSubstr("\nSubcommands:\n"));
  for (const char* sub : {"run", "compare", "injury", "muscle", "sweep", "validate", "reproduce"})
    EXPECT_THAT(r.out, HasSubstr(std::string("\n  ") + sub + " ")) << sub;
  {  // compare is no longer reserved
    const std::size_t at = r.out.find("\n  compare ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_THAT(r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1), ::testing::Not(HasSubstr("[not in this version yet]")));
  }
  {  // reproduce is no longer reserved
    const std::size_t at = r.out.find("\n  reproduce ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_THAT(r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1), ::testing::Not(HasSubstr("[not in this version yet]")));
  }
  for (const char* sub : {"sweep", "validate"}) {  // each line says the command is reserved
    const std::size_t at = r.out.find(std::string("\n  ") + sub + " ");
    ASSERT_NE(at, std::string::npos) << sub;
    EXPECT_THAT(r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1), HasSubstr("[not in this version yet]")) << sub;
  }
  EXPECT_EQ(r.err, "");
}

// README: `pedimpact injury data/samples/head_impact_sample.csv --time t_s --head ax_mps2,ay_mps2,az_mps2`; HIC15
// against the sample's independent computation (data/samples/head_impact_sample.expected.yaml, 1e-9 relative as in
// tests/injury/hand_check_test.cpp).
TEST(Pedimpact, InjuryOnTheBundledSampleWritesTheSummary) {
  const ped::test::TempDir tmp;
  const std::string out = tmp / "out";
  const Result r = pedimpact(tmp, workdir(tmp),
                             {"injury", kSource + "/data/samples/head_impact_sample.csv", "--time", "t_s", "--head",
                              "ax_mps2,ay_mps2,az_mps2", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("  HIC15 = 329.8   window [18.10, 23.90] ms"));
  EXPECT_THAT(r.out, HasSubstr("results in " + out + "/ (injury.json, filtered.csv, summary.json, run.log)"));
  const nlohmann::json s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "normal termination");
  EXPECT_EQ(s["command"], "injury");
  ASSERT_TRUE(s["results"].contains("hic15")) << s.dump(1);
  const double expected =
      YAML::LoadFile(kSource + "/data/samples/head_impact_sample.expected.yaml")["cfc1000"]["hic15"].as<double>();
  EXPECT_NEAR(s["results"]["hic15"].get<double>(), expected, 1e-9 * expected);
  EXPECT_TRUE(is_empty_dir(workdir(tmp))) << "with -o nothing goes to the working directory";
}

TEST(Pedimpact, InjuryMissingFileIsOneLineAndExitCode2) {
  const ped::test::TempDir tmp;
  const std::string in = tmp / "nope.csv", out = tmp / "out";
  const Result r = pedimpact(tmp, workdir(tmp), {"injury", in, "--head", "ax_g,ay_g,az_g", "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact injury: error: " + in + ": cannot open the file (does it exist and is it readable?)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(is_empty_dir(workdir(tmp)));
}

// `run --data DIR`: another data directory; one that does not exist is bad input (exit code 2, nothing written), and
// a copy of the shipped data gives the run its bodies, vehicles and injury data.
TEST(Pedimpact, RunDataDirectoryMustExistAndIsUsed) {
  const ped::test::TempDir tmp;
  const std::string out = tmp / "out", missing = tmp / "no-data";
  const std::string scn = kSource + "/scenarios/tb024/fcr-40kmh.yaml";
  Result r = pedimpact(tmp, workdir(tmp), {"run", scn, "--data", missing, "-o", out});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--data"));
  EXPECT_THAT(r.err, HasSubstr(missing));
  EXPECT_FALSE(fs::exists(out));
  const std::string data = tmp / "data";
  fs::copy(kSource + "/data", data, fs::copy_options::recursive);
  r = pedimpact(tmp, workdir(tmp),
                {"run", scn, "--data", data, "-o", out, "--no-report", "--set", "body.soft_muscles=false", "--set",
                 "simulation.backend=ode", "--set", "simulation.duration_s=0.01"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
}

TEST(Pedimpact, InjuryUnknownColumnNamesItAndTheColumns) {
  const ped::test::TempDir tmp;
  const std::string in = kSource + "/data/samples/head_impact_sample.csv", out = tmp / "out";
  const Result r =
      pedimpact(tmp, workdir(tmp), {"injury", in, "--time", "t_s", "--head", "ax_mps2,ay_mps2,aZ_mps2", "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact injury: error: " + in +
                       ": no column 'aZ_mps2' (the columns are: t_s, ax_mps2, ay_mps2, az_mps2)\n");
  EXPECT_FALSE(fs::exists(out));
}

// README "Single-muscle rigs": the concentric piglet experiment with the 100 g load.
TEST(Pedimpact, MuscleRigWritesCsvAndSummary) {
  const ped::test::TempDir tmp;
  const std::string out = tmp / "rig";
  const Result r = pedimpact(tmp, workdir(tmp), {"muscle", kSource + "/data/muscles/rigs/piglet_isotonic.yaml", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, StartsWith("muscle rig piglet_isotonic (isotonic, ehtm, cvode): F_MTC peak "));
  EXPECT_THAT(r.out, HasSubstr(" -> " + out + "\n"));
  const nlohmann::json s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "normal termination");
  for (const char* k : {"f_mtc_peak_N", "v_ce_min_mps", "q_peak"}) EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_TRUE(fs::exists(out + "/muscle.csv"));
}

// README "Scenario files": every problem with file:line:column, key path, expected and found; exit code 2 and
// nothing written ("reported in one clear message before anything is written").
TEST(Pedimpact, RunWithABadScenarioReportsEveryProblemAndWritesNothing) {
  const ped::test::TempDir tmp;
  const std::string scn = tmp / "scn.yaml", out = tmp / "out";
  std::ofstream(scn) << "name: bad\n"
                        "vehicle:\n"
                        "  type: fcr\n"
                        "  speed_kmh: -5\n"
                        "simulation:\n"
                        "  dt_s: 1.0e-4\n"
                        "  duraton_s: 0.1\n";
  const std::string cwd = workdir(tmp);
  const Result r = pedimpact(tmp, cwd, {"run", scn, "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact run: error: 2 problems in " + scn + ":\n  " + scn +
                       ":4:14: vehicle.speed_kmh: expected a number in (0, 200] km/h, found -5\n  " + scn +
                       ":7:3: simulation.duraton_s: unknown key (did you mean 'duration_s'?)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(is_empty_dir(cwd)) << "no results/ folder either";
}

// A real run: quiet standing, rigid body, 20 ms.
TEST(Pedimpact, RunStandingRigidShortEndsInNormalTermination) {
  const ped::test::TempDir tmp;
  const std::string out = tmp / "standing";
  const Result r = pedimpact(tmp, workdir(tmp),
                             {"run", kSource + "/scenarios/standing.yaml", "--set", "body.soft_muscles=false", "--set",
                              "simulation.duration_s=0.02", "-o", out, "--no-report"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "pedimpact run standing: normal termination; results in " + out + "\n");
  const nlohmann::json s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "normal termination");
  EXPECT_FALSE(s.contains("reason"));
  EXPECT_NEAR(s["simulated_time_s"].get<double>(), 0.02, 1e-9);
  for (const char* f : {"trajectories.csv", "joints.csv", "timeseries.csv", "run.log"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(out + "/report.html")) << "--no-report";
}

TEST(Pedimpact, ReservedCommandsSaySoAndExitWith2) {
  for (const std::string cmd : {"sweep", "validate"}) {
    SCOPED_TRACE(cmd);
    const ped::test::TempDir tmp;
    const std::string cwd = workdir(tmp);
    const Result r = pedimpact(tmp, cwd, {cmd});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "pedimpact " + cmd + ": error: '" + cmd +
                         "' is reserved for a later pedimpact version and is not available in this build\n");
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(is_empty_dir(cwd));
  }
}

// ---- pedimpact compare (scenarios/compare.h) ----------------------------------------------------------------

const std::string kPaper = kSource + "/scenarios/paper-fcr-20kmh.yaml";

TEST(Pedimpact, CompareUnknownModelIsOneLineAndWritesNothing) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp), out = tmp / "cmp";
  const std::string msg =
      "pedimpact compare: error: --models: unknown muscle model 'active' (the models are passive, 1d, hybrid)\n";
  Result r = pedimpact(tmp, cwd, {"compare", kPaper, "--models", "passive,active", "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, msg);
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  r = pedimpact(tmp, cwd, {"compare", kPaper, "--models", "active"});  // the default folder would be results/compare-...
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, msg);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(is_empty_dir(cwd)) << "no results/ folder";
}

TEST(Pedimpact, CompareBadVariantExits2BeforeAnythingIsWritten) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp), out = tmp / "cmp";
  Result r = pedimpact(tmp, cwd,
                       {"compare", kPaper, "--set", "body.soft_muscles=false", "--variant", "good:vehicle.speed_kmh=30",
                        "--variant", "bad:vehicle.sped_kmh=40", "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact compare: error: variant 'bad': 1 problem in " + kPaper +
                       ":\n  --set vehicle.sped_kmh=40: vehicle.sped_kmh: unknown key\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out)) << "not even the good variant's folder";
  EXPECT_TRUE(is_empty_dir(cwd));
  // A name with a path separator would put its folder outside DIR (here tmp/x).
  r = pedimpact(tmp, cwd, {"compare", kPaper, "--variant", "../x:body.soft_muscles=false", "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact compare: error: --variant '../x:body.soft_muscles=false': the variant name '../x' must be "
                   "a plain folder name (letters, digits, '_', '-', '.', '+'; no path separator)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(tmp / "x"));
  EXPECT_TRUE(is_empty_dir(cwd));
}

TEST(Pedimpact, CompareTwoEnginesWritesTheComparisonAndEachRunsFolder) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp), out = tmp / "cmp";
  const Result r = pedimpact(tmp, cwd,
                             {"compare", kPaper, "--set", "simulation.duration_s=0.02", "--set", "body.soft_muscles=false",
                              "--variant", "a:simulation.backend=ode", "--variant", "b:simulation.backend=bullet", "-o",
                              out, "-j", "2", "--no-report"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string pad(15, ' ');  // the names are printed in 16 columns
  EXPECT_EQ(r.out, "pedimpact compare paper-fcr-20kmh: 2 runs, 2 at a time, into " + out + "\n"
                   "  a" + pad + " normal termination\n"
                   "  b" + pad + " normal termination\n"
                   "pedimpact compare paper-fcr-20kmh: 2 of 2 runs in normal termination; " + out + "/comparison.html\n");
  for (const char* f : {"comparison.json", "comparison.html", "a/summary.json", "b/summary.json"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(out + "/a/report.html")) << "--no-report";
  const nlohmann::json c = read_json(out + "/comparison.json");
  EXPECT_EQ(c["scenario"], "paper-fcr-20kmh");
  ASSERT_EQ(c["models"].size(), 2u) << c.dump(1);
  EXPECT_EQ(c["models"]["a"]["backend"], "ode");
  EXPECT_EQ(c["models"]["b"]["backend"], "bullet");
  for (const char* v : {"a", "b"}) {
    EXPECT_EQ(c["models"][v]["status"], "normal termination") << v;
    EXPECT_EQ(c["models"][v]["steps"], 200) << v;
    EXPECT_EQ(read_json(out + "/" + v + "/summary.json")["status"], "normal termination") << v;
  }
  EXPECT_TRUE(is_empty_dir(cwd)) << "with -o nothing goes to the working directory";
}

TEST(Pedimpact, CompareWithAFailingVariantExits1AndSaysWhy) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp), out = tmp / "cmp";
  const Result r = pedimpact(tmp, cwd,
                             {"compare", kPaper, "--set", "simulation.duration_s=0.02", "--set", "body.soft_muscles=false",
                              "--variant", "ok:vehicle.lateral_offset_m=0", "--variant", "miss:vehicle.lateral_offset_m=1.9",
                              "-o", out, "-j", "2", "--no-report"});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr(std::string("\n  ok") + std::string(14, ' ') + " normal termination\n"));
  EXPECT_THAT(r.out, HasSubstr(std::string("\n  miss") + std::string(12, ' ') +
                               " error termination: bad input: vehicle 'fcr': it does not reach the pedestrian"));
  EXPECT_THAT(r.out, HasSubstr("\npedimpact compare paper-fcr-20kmh: 1 of 2 runs in normal termination; " + out +
                               "/comparison.html\n"));
  const nlohmann::json c = read_json(out + "/comparison.json");
  EXPECT_EQ(c["models"]["ok"]["status"], "normal termination");
  EXPECT_EQ(c["models"]["miss"]["status"], "error termination");
  EXPECT_TRUE(fs::exists(out + "/comparison.html"));
}

// --models passive alone, without -o: one run into results/compare-<scenario name>/ of the working directory.
TEST(Pedimpact, ComparePassiveModelIntoTheDefaultFolder) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp);
  const Result r = pedimpact(tmp, cwd,
                             {"compare", kPaper, "--models", "passive", "--set", "simulation.duration_s=0.02", "--set",
                              "body.soft_muscles=false", "-j", "8", "--no-report"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string dir = "results/compare-paper-fcr-20kmh";
  EXPECT_EQ(r.out, "pedimpact compare paper-fcr-20kmh: 1 run, 1 at a time, into " + dir + "\n"
                   "  passive          normal termination\n"
                   "pedimpact compare paper-fcr-20kmh: 1 of 1 runs in normal termination; " + dir + "/comparison.html\n");
  const nlohmann::json c = read_json(cwd + "/" + dir + "/comparison.json");
  ASSERT_EQ(c["models"].size(), 1u) << c.dump(1);
  EXPECT_EQ(c["models"]["passive"]["status"], "normal termination");
  EXPECT_EQ(c["models"]["passive"]["muscles"], "passive");
  EXPECT_EQ(read_json(cwd + "/" + dir + "/passive/summary.json")["variant"]["overrides"],
            nlohmann::json::array({"muscles.representation=passive"}));
  EXPECT_TRUE(fs::exists(cwd + "/" + dir + "/comparison.html"));
}

// The "Done when": compare passive against 1d. Here on ode with the rigid body, 0.3 s (the whole impact, a
// second per run); on bullet both runs would carry the soft volumes (docs/muscles-1d.md).
TEST(Pedimpact, ComparePassiveAnd1dMuscles) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp), out = tmp / "cmp";
  const Result r = pedimpact(tmp, cwd,
                             {"compare", kPaper, "--models", "passive,1d", "--set", "simulation.backend=ode", "--set",
                              "body.soft_muscles=false", "-j", "2", "--no-report", "-o", out});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const nlohmann::json c = read_json(out + "/comparison.json");
  ASSERT_EQ(c["models"].size(), 2u) << c.dump(1);
  for (const char* m : {"passive", "1d"}) {
    EXPECT_EQ(c["models"][m]["status"], "normal termination") << m;
    EXPECT_EQ(c["models"][m]["muscles"], m);
    EXPECT_GT(c["models"][m]["hic15"].get<double>(), 0.0) << m;
  }
  EXPECT_TRUE(fs::exists(out + "/1d/muscles.csv"));
  EXPECT_FALSE(fs::exists(out + "/passive/muscles.csv"));
  // The 1d run's muscles: both legs fed the paper's Table 2 levels (the scenario's activation file). From rest the
  // Hatze activity approaches the level from below (dγ/dt = m (STIM - γ), 1/m = 88 ms): tibialis anterior, level
  // 0.6, reaches 0.569 in the 300 ms (measured).
  const double ta = c["models"]["1d"]["muscles_1d.muscles.tibialis_anterior_r.activation_max"].get<double>();
  EXPECT_GT(ta, 0.5);
  EXPECT_LE(ta, 0.6 + 1e-9);
  EXPECT_FALSE(c["models"]["passive"].contains("muscles_1d.ce_work_J"));
  EXPECT_TRUE(fs::exists(out + "/comparison.html"));
}

// Bad activation input in a 1d scenario: exit code 2, one message with file:line:column and the key path.
TEST(Pedimpact, RunWithBadActivationInputExits2WithFileLine) {
  const ped::test::TempDir tmp;
  const std::string scn = tmp / "scn.yaml", out = tmp / "out";
  std::ofstream(scn) << "name: bad\n"
                        "muscles:\n"
                        "  representation: 1d\n"
                        "  activation:\n"
                        "    soleus_x: 0.5\n"
                        "    tibialis_anterior: 1.5\n"
                        "    semitendinosus: [[0.1, 0.5], [0.05, 0.6]]\n"
                        "  controller: {type: lambda, k_p: -2}\n";
  const std::string cwd = workdir(tmp);
  const Result r = pedimpact(tmp, cwd, {"run", scn, "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact run: error: 4 problems in " + scn + ":\n  " + scn +
                       ":5:15: muscles.activation.soleus_x: unknown muscle 'soleus_x' (known: semitendinosus, "
                       "biceps_femoris_long_head, rectus_femoris, vastus_medialis, gastrocnemius_medialis, "
                       "gastrocnemius_lateralis, tibialis_anterior, soleus, vastus_lateralis, vastus_intermedius; plain "
                       "for both sides or with the suffix _r or _l for one side)\n  " + scn +
                       ":6:24: muscles.activation.tibialis_anterior: expected a number in [0, 1], found 1.5\n  " + scn +
                       ":7:35: muscles.activation.semitendinosus[1][0]: t_s must increase strictly from row to row, found "
                       "0.05 s after 0.1 s\n  " + scn + ":8:35: muscles.controller.k_p: expected a number >= 0, found -2\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
}

// A run writes its checkpoints into its folder; a checkpoint of another body posture is bad input: one line, exit 2.
TEST(Pedimpact, CheckpointOfAnotherPostureExits2InOneLine) {
  const ped::test::TempDir tmp;
  const std::string swing = tmp / "swing", out = tmp / "out", scn = kSource + "/scenarios/gait-swing.yaml";
  Result r = pedimpact(tmp, workdir(tmp),
                       {"run", scn, "--set", "simulation.duration_s=0.01", "--set", "output.checkpoint_times_s=[0.005]",
                        "-o", swing, "--no-report"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string cp = swing + "/checkpoint_0.005000.json";
  ASSERT_TRUE(fs::exists(cp));
  EXPECT_EQ(read_json(swing + "/summary.json")["checkpoints"][0]["file"], "checkpoint_0.005000.json");
  r = pedimpact(tmp, workdir(tmp), {"run", scn, "--set", "initial_state=" + cp, "--set", "body.posture=standing", "-o", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact run: error: initial_state " + cp +
                       ": the checkpoint was made with body.posture = \"gait_start\", this scenario has \"standing\" (a "
                       "checkpoint restores only into the same body, mesh and muscles)\n");
  EXPECT_EQ(r.out, "");
}

}  // namespace

// ---- pedimpact reproduce (scenarios/reproduce/reproduce.h) ---------------------------------------------------------

TEST(Pedimpact, ReproduceSomethingElseThanThePaperIsBadInput) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp);
  const Result r = pedimpact(tmp, cwd, {"reproduce", "thesis", "--quick"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "pedimpact reproduce: error: reproduce: unknown experiment 'thesis' (expected: paper, the seed paper "
                   "26-0163)\n");
  EXPECT_TRUE(is_empty_dir(cwd));
}

TEST(Pedimpact, ReproduceWithABadOverrideRunsNothing) {
  const ped::test::TempDir tmp;
  const std::string cwd = workdir(tmp);
  const Result r = pedimpact(tmp, cwd, {"reproduce", "paper", "--quick", "-o", "out", "--set", "simulation.dt_s=-1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("pedimpact reproduce: error: variant 'swing-1d': 1 problem in "));
  EXPECT_THAT(r.err, HasSubstr("gait-swing.yaml:\n  --set simulation.dt_s=-1: simulation.dt_s: expected a number in "
                               "[1e-07, 0.01] s, found -1\n"));
  EXPECT_FALSE(fs::exists(cwd + "/out")) << "nothing is written for bad input";
}
