# Tests of ped::muscle_paths (bodies/paths): unit tests one per source file on tiny inline models
# (tests/bodies_soft/test_models.h); the validation test reads the published Rajagopal 2016 model.
ped_add_test(NAME bodies_paths_osim_test SOURCES osim_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_paths_am50_map_test SOURCES am50_map_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_paths_wrap_test SOURCES wrap_test.cpp LIBS ped::muscle_paths LABELS unit)
ped_add_test(NAME bodies_paths_muscle_path_test SOURCES muscle_path_test.cpp LIBS ped::soft_muscles LABELS unit)
ped_add_test(NAME bodies_paths_osim_rajagopal_test SOURCES osim_rajagopal_test.cpp LIBS ped::soft_muscles
             LABELS validation)
