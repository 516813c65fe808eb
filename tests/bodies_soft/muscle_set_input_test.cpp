// Unit tests (not validation: configuration and input errors, no outside reference) of bodies/soft/muscle_set.h:
// the scenario's body.muscle_mesh keys override the library defaults, a bad value and a missing muscle directory
// are input errors. Moved out of muscle_set_test.cpp (validation) unchanged.
#include "bodies/soft/muscle_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/config.h"
#include "engine/core/error.h"

using namespace ped::bodies::soft;
using ::testing::HasSubstr;

namespace {

const MuscleLibrary& lib() {
  static const MuscleLibrary l = load_muscle_library();
  return l;
}

}  // namespace

TEST(LegMuscles, ScenarioMeshKeysOverrideTheDefaults) {
  auto doc = ped::config::Document::parse("body:\n  muscle_mesh:\n    elements_per_length: 20\n    cross_section_cells: 4\n",
                                          "scn.yaml");
  const MeshSettings m = read_mesh_settings(doc.root()["body"]["muscle_mesh"], lib().mesh);
  EXPECT_NO_THROW(doc.finish());
  EXPECT_EQ(m.elements_per_length, 20);
  EXPECT_EQ(m.cross_section_cells, 4);
  auto empty = ped::config::Document::parse("body: {}\n", "scn.yaml");
  EXPECT_EQ(read_mesh_settings(empty.root()["body"]["muscle_mesh"], lib().mesh).elements_per_length, 12);
  auto bad = ped::config::Document::parse("body:\n  muscle_mesh: {cross_section_cells: 0}\n", "scn.yaml");
  read_mesh_settings(bad.root()["body"]["muscle_mesh"], lib().mesh);
  try {
    bad.finish();
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("body.muscle_mesh.cross_section_cells: expected a whole number in [1, 50], found 0"));
  }
}

TEST(LegMuscles, MissingDirectoryIsAnInputError) {
  EXPECT_THROW(load_muscle_library("/nonexistent/muscles"), ped::InputError);
}
