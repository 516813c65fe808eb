if(NOT TARGET ped_reproduce)
  return()
endif()
ped_add_test(NAME reproduce_paper_items_test SOURCES paper_items_test.cpp LIBS ped::reproduce LABELS unit)
ped_add_test(NAME reproduce_measure_test SOURCES measure_test.cpp LIBS ped::reproduce LABELS unit)
ped_add_test(NAME reproduce_paper_page_test SOURCES paper_page_test.cpp LIBS ped::reproduce LABELS unit)
# The whole reproduction in quick mode (about 2 minutes on 2 cores): every run normal, issue 14's checks, every
# item measured but the ones the swing cannot reach, paper.json and paper.html through the pedimpact program.
ped_add_test(NAME reproduce_quick_test SOURCES reproduce_quick_test.cpp LIBS ped::reproduce LABELS validation TIMEOUT 1200)
target_compile_definitions(reproduce_quick_test PRIVATE PED_EXE="$<TARGET_FILE:pedimpact>")
add_dependencies(reproduce_quick_test pedimpact)
