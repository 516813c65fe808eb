# Tests in three tiers, as ctest labels: unit, regression, validation.
#   ped_add_test(NAME injury_hic_test SOURCES injury/hic_test.cpp LIBS ped::injury LABELS unit)
# One test file per source file for unit tests; a test binary's cases are discovered one by one.
include(GoogleTest)

function(ped_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main ped_warnings)
  target_include_directories(${T_NAME} PRIVATE ${PED_SOURCE_ROOT})
  target_compile_definitions(${T_NAME} PRIVATE PED_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               PED_SOURCE_DIR="${PED_SOURCE_ROOT}")
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_NAME}."
                       PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

foreach(m IN ITEMS core engine injury muscles bodies bodies_paths bodies_soft bodies_soft_rig bodies_lines vehicles scenarios reproduce apps regression)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
