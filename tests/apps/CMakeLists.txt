# End-to-end tests of the pedimpact executable (apps/): exit codes, messages and outputs through the real program.
# They take seconds, so they are unit tests.
ped_add_test(NAME apps_pedimpact_test SOURCES pedimpact_test.cpp LIBS nlohmann_json::nlohmann_json yaml-cpp LABELS unit)
target_compile_definitions(apps_pedimpact_test PRIVATE PED_EXE="$<TARGET_FILE:pedimpact>")
add_dependencies(apps_pedimpact_test pedimpact)
