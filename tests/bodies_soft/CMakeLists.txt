# Tests of ped::soft_muscles (bodies/soft): unit tests one per source file on tiny inline models
# (test_models.h), plus the input errors and arithmetic moved out of the validation binaries (*_input_test,
# stability_substeps_test); validation tests on the published Rajagopal 2016 model, the AM50 leg-muscle data and
# the analytic element stability limit; regression tests pinning the code's own documented outputs.
ped_add_test(NAME bodies_soft_centerline_test SOURCES centerline_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_soft_tet_mesh_test SOURCES tet_mesh_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_soft_material_test SOURCES material_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_soft_muscle_volume_test SOURCES muscle_volume_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_soft_soft_body_test SOURCES soft_body_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_soft_stability_test SOURCES stability_test.cpp LIBS ped::soft_muscles LABELS validation)
ped_add_test(NAME bodies_soft_stability_substeps_test SOURCES stability_substeps_test.cpp LIBS ped::soft_muscles
             LABELS unit)
ped_add_test(NAME bodies_soft_muscle_set_test SOURCES muscle_set_test.cpp LIBS ped::soft_muscles LABELS validation)
ped_add_test(NAME bodies_soft_muscle_set_input_test SOURCES muscle_set_input_test.cpp LIBS ped::soft_muscles
             LABELS unit)
ped_add_test(NAME bodies_soft_muscle_set_regression_test SOURCES muscle_set_regression_test.cpp LIBS ped::soft_muscles
             LABELS regression)
# body_muscles_test: the unit test of body_muscles.cpp (bookkeeping and an input error, no outside reference).
ped_add_test(NAME bodies_soft_body_muscles_test SOURCES body_muscles_test.cpp LIBS ped::soft_muscles ped::engine
             LABELS unit)
