if(NOT TARGET ped_scenarios)
  return()
endif()
ped_add_test(NAME scenarios_scenario_test SOURCES scenario_test.cpp LIBS ped::scenarios LABELS unit)
ped_add_test(NAME scenarios_report_test SOURCES report_test.cpp LIBS ped::scenarios nlohmann_json::nlohmann_json LABELS unit)
ped_add_test(NAME scenarios_vtk_test SOURCES vtk_test.cpp LIBS ped::scenarios LABELS unit)
target_compile_definitions(scenarios_vtk_test PRIVATE PED_CHECK_VTK_PY="${CMAKE_CURRENT_SOURCE_DIR}/check_vtk.py")
ped_add_test(NAME scenarios_run_test SOURCES run_test.cpp LIBS ped::scenarios nlohmann_json::nlohmann_json LABELS validation
             TIMEOUT 900)
