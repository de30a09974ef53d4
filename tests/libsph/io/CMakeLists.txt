sph_add_test(case_reader_test LABELS unit SOURCES case_reader_test.cpp LIBS sph::io)
sph_add_test(data_cases_test LABELS unit SOURCES data_cases_test.cpp LIBS sph::io)
sph_add_test(snapshot_checkpoint_test LABELS unit SOURCES snapshot_checkpoint_test.cpp LIBS sph::io)
sph_add_test(outcome_state_test LABELS unit SOURCES outcome_state_test.cpp LIBS sph::io)
