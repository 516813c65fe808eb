// Unit tests of the run directory: the crash-safe summary.json protocol and run.log.
#include "engine/core/output.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/core/error.h"
#include "tests/test_tmpdir.h"

using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {
nlohmann::json read_json(const std::string& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(RunDirectory, ProvisionalSummarySaysErrorTerminationUntilFinished) {
  const ped::test::TempDir tmp;
  const std::string d = tmp / "run";
  ped::output::RunDirectory run(d, "injury");
  auto j = read_json(run.path("summary.json"));
  EXPECT_EQ(j["status"], "error termination");
  EXPECT_THAT(j["reason"].get<std::string>(), HasSubstr("incomplete"));
  EXPECT_EQ(j["command"], "injury");
  run.summary()["hic15"] = 123.4;
  run.finish_normal();
  j = read_json(run.path("summary.json"));
  EXPECT_EQ(j["status"], "normal termination");
  EXPECT_FALSE(j.contains("reason"));
  EXPECT_DOUBLE_EQ(j["hic15"].get<double>(), 123.4);
  EXPECT_TRUE(fs::exists(run.path("run.log")));
}

TEST(RunDirectory, ErrorAndExceptionPathsKeepWhatWasWritten) {
  const ped::test::TempDir tmp;
  const std::string d = tmp / "run";
  {
    ped::output::RunDirectory run(d, "run");
    run.finish_error("solver diverged at t = 0.12 s");
  }
  auto j = read_json(d + "/summary.json");
  EXPECT_EQ(j["status"], "error termination");
  EXPECT_EQ(j["reason"], "solver diverged at t = 0.12 s");
  std::ifstream log(d + "/run.log");
  std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("error termination: solver diverged at t = 0.12 s"));

  try {
    ped::output::RunDirectory run(d, "run");
    run.summary()["steps"] = 10;
    throw std::runtime_error("boom");
  } catch (const std::runtime_error&) {
  }
  j = read_json(d + "/summary.json");
  EXPECT_EQ(j["status"], "error termination");
  EXPECT_THAT(j["reason"].get<std::string>(), HasSubstr("aborted"));
  EXPECT_EQ(j["steps"], 10);
}

TEST(RunDirectory, UncreatableDirectoryIsAnInputError) {
  const ped::test::TempDir tmp;
  const std::string f = tmp / "a_file";
  { std::ofstream(f) << "x"; }
  EXPECT_THROW(ped::output::RunDirectory(f + "/sub", "run"), ped::InputError);
}

// One lifecycle for every command's run directory: normal termination for an empty reason, error termination
// with the reason returned or with a NumericalError's message, and bad input / internal errors written as the
// reason and passed on to the command.
TEST(RunInDirectory, FinishesTheDirectoryFromWhatTheBodyDid) {
  const ped::test::TempDir tmp;
  const auto status = [&](const std::string& d) { return read_json(d + "/summary.json"); };
  const std::string a = tmp / "a", b = tmp / "b", c = tmp / "c", d = tmp / "d", e = tmp / "e";
  EXPECT_EQ(ped::output::run_in_directory(a, "run", [](ped::output::RunDirectory& o) {
              o.summary()["x"] = 1;
              return std::string();
            }),
            "");
  EXPECT_EQ(status(a)["status"], "normal termination");
  EXPECT_EQ(status(a)["x"], 1);
  EXPECT_EQ(ped::output::run_in_directory(b, "run", [](ped::output::RunDirectory&) { return std::string("stopped"); }),
            "stopped");
  EXPECT_EQ(status(b)["status"], "error termination");
  EXPECT_EQ(status(b)["reason"], "stopped");
  EXPECT_EQ(ped::output::run_in_directory(c, "run",
                                          [](ped::output::RunDirectory&) -> std::string {
                                            throw ped::NumericalError("the solution is no longer finite");
                                          }),
            "the solution is no longer finite");
  EXPECT_EQ(status(c)["reason"], "the solution is no longer finite");
  EXPECT_THROW(ped::output::run_in_directory(d, "run",
                                             [](ped::output::RunDirectory&) -> std::string {
                                               throw ped::InputError("vehicle 'fcr': it does not reach the pedestrian");
                                             }),
               ped::InputError);
  EXPECT_EQ(status(d)["status"], "error termination");
  EXPECT_EQ(status(d)["reason"], "bad input: vehicle 'fcr': it does not reach the pedestrian");
  EXPECT_THROW(ped::output::run_in_directory(e, "run",
                                             [](ped::output::RunDirectory&) -> std::string {
                                               throw std::logic_error("recorder 'x' wrote 2 values");
                                             }),
               std::logic_error);
  EXPECT_EQ(status(e)["reason"], "internal error: recorder 'x' wrote 2 values");
}
