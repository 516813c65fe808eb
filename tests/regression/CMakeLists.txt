# The regression tier (ctest label regression): the shipped scenarios and muscle rigs against stored references of
# the code's own results (references/*.json), one tolerance per quantity (tolerances.yaml); regenerate them on
# purpose with regenerate.sh. run_set.sh and compare_runs.py (byte identity of a refactor) are scripts, not tests.
if(NOT TARGET ped_scenarios)
  return()
endif()
ped_add_test(NAME scenarios_regression_test SOURCES scenarios_regression_test.cpp
             LIBS ped::scenarios ped::muscles nlohmann_json::nlohmann_json yaml-cpp spdlog::spdlog fmt::fmt
             LABELS regression TIMEOUT 900)
