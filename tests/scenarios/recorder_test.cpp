// Recorders (scenarios/recorder.h): columns declared once and grouped by file in the order the recorders were
// added, exactly the declared number of values at every sample (checked), nothing written without a directory.
#include "scenarios/recorder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/core/csv.h"
#include "tests/test_tmpdir.h"

using ::testing::HasSubstr;
using namespace ped::scenarios;

namespace {

/// Writes `n` values (t, 2t, ...) into `file` under columns c0..c{declared-1}, and counts its calls.
class Fake final : public Recorder {
 public:
  Fake(std::string name, std::string file, std::size_t declared, std::size_t writes)
      : name_(std::move(name)), file_(std::move(file)), declared_(declared), writes_(writes) {}
  std::string name() const override { return name_; }
  std::string file() const override { return file_; }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    for (std::size_t i = 0; i < declared_; ++i) c.push_back(name_ + "_c" + std::to_string(i));
    return c;
  }
  void on_step(const Sim&) override { ++steps; }
  void on_sample(const Sim&, SampleFrame& f, std::vector<double>& row) override {
    ++samples;
    for (std::size_t i = 0; i < writes_; ++i) row.push_back(f.t() * double(i + 1));
  }
  void finish(const Sim&, RunResult& r) override { r.warnings.push_back(name_ + " finished"); }
  int steps = 0, samples = 0;

 private:
  std::string name_, file_;
  std::size_t declared_, writes_;
};

}  // namespace

TEST(Recorders, GroupColumnsByFileInTheOrderAdded) {
  ped::test::TempDir dir;
  Sim sim;  // the fakes read nothing of it
  Recorders rec;
  auto a = std::make_unique<Fake>("a", "one.csv", 2, 2);
  auto b = std::make_unique<Fake>("b", "two.csv", 1, 1);
  auto c = std::make_unique<Fake>("c", "one.csv", 1, 1);
  auto d = std::make_unique<Fake>("d", "", 0, 0);
  Fake* pa = a.get();
  Fake* pd = d.get();
  rec.add(std::move(a));
  rec.add(std::move(b));
  rec.add(std::move(c));
  rec.add(std::move(d));
  rec.open(dir.path().string());
  rec.on_step(sim);
  rec.on_sample(sim, 0.0);
  rec.on_sample(sim, 0.5);
  RunResult r;
  rec.finish(sim, r);
  EXPECT_EQ(pa->steps, 1);
  EXPECT_EQ(pa->samples, 2);
  EXPECT_EQ(pd->samples, 2);  // a recorder without a file still sees every sample
  EXPECT_EQ(r.warnings, (std::vector<std::string>{"a finished", "b finished", "c finished", "d finished"}));
  const auto one = ped::csv::read((dir.path() / "one.csv").string());
  EXPECT_EQ(one.names, (std::vector<std::string>{"t_s", "a_c0", "a_c1", "c_c0"}));
  ASSERT_EQ(one.rows(), 2u);
  EXPECT_EQ(one.column("a_c1")[1], 1.0);
  EXPECT_EQ(one.column("c_c0")[1], 0.5);
  const auto two = ped::csv::read((dir.path() / "two.csv").string());
  EXPECT_EQ(two.names, (std::vector<std::string>{"t_s", "b_c0"}));
}

TEST(Recorders, WithoutADirectoryNothingIsWritten) {
  ped::test::TempDir dir;
  Sim sim;
  Recorders rec;
  rec.add(std::make_unique<Fake>("a", "one.csv", 1, 1));
  rec.open("");
  rec.on_sample(sim, 0.0);
  RunResult r;
  rec.finish(sim, r);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  EXPECT_FALSE(std::filesystem::exists("one.csv"));
}

TEST(Recorders, ARecorderThatWritesOtherThanItDeclaredStopsWithItsName) {
  Sim sim;
  Recorders rec;
  rec.add(std::make_unique<Fake>("sections", "timeseries.csv", 3, 2));
  rec.open("");
  try {
    rec.on_sample(sim, 0.0);
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "recorder 'sections' wrote 2 values at an output sample but declares 3 columns in timeseries.csv");
  }
  Recorders none;
  none.add(std::make_unique<Fake>("snap", "", 0, 1));
  none.open("");
  EXPECT_THROW(none.on_sample(sim, 0.0), std::logic_error);
}
