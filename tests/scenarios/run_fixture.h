// A scenario run into a run directory of the test's own (removed with the result), for the run-level tests.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/output.h"
#include "scenarios/run.h"
#include "scenarios/scenario.h"
#include "tests/test_tmpdir.h"

namespace ped::scenarios::test {

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

struct Ran {
  std::unique_ptr<ped::test::TempDir> tmp;  ///< removed with the result
  std::filesystem::path dir;
  bool ok = false;
  nlohmann::json summary;
};

/// Runs scenarios/`file` with the overrides `set` into a temporary run directory named `tag` (no report).
inline Ran run(const std::string& file, const std::vector<std::string>& set, const std::string& tag,
               std::function<bool(double)> on_sample = {}) {
  Ran r;
  r.tmp = std::make_unique<ped::test::TempDir>();
  r.dir = r.tmp->path() / tag;
  const Scenario s = load_scenario(std::string(PED_SOURCE_DIR) + "/scenarios/" + file, set);
  r.ok = ped::output::run_in_directory(r.dir.string(), "run", [&](ped::output::RunDirectory& out) {
           RunOptions opt;
           opt.report = false;
           opt.on_sample = std::move(on_sample);
           return run_scenario(s, &out, opt).reason;
         }).empty();
  r.summary = read_json(r.dir / "summary.json");
  return r;
}

}  // namespace ped::scenarios::test
