# Integration tests of the programs and of the installed package (label: integration).
#
# cli_test drives the real sph-run binary on the small cases in cases/ (restart, bad input,
# divergence, command line); each test works in its own folder under runs/ here.
sph_add_test(cli_test LABELS integration SOURCES sph_run_test.cpp LIBS sph::io)
target_compile_definitions(cli_test PRIVATE
  SPH_RUN_EXE="$<TARGET_FILE:sph-run>"
  SPH_CLI_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases"
  SPH_CLI_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(cli_test sph-run)

# The installed package: install this build into a scratch prefix, build tests/consumer (a
# separate project doing find_package(sph)) against it, and run it.
add_test(NAME InstalledPackage.ConsumerProjectBuildsAndRuns
  COMMAND ${CMAKE_COMMAND}
    -DSPH_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_SOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DCONFIG=$<CONFIG>
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCASE_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cases/dam_break_small_2d.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_consumer.cmake)
# It compiles a program: run alone, so `ctest -j` neighbours do not double its ~12 s.
set_tests_properties(InstalledPackage.ConsumerProjectBuildsAndRuns PROPERTIES
  LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)

# The build fingerprint that decides whether sph-batch may finish a saved case
# (cmake/SourceFingerprint.cmake): it follows the sources and compiler settings, not commits.
add_test(NAME BuildFingerprint.FollowsTheSourcesAndFlagsNotTheRestOfTheTree
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/SourceFingerprint.cmake
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fingerprint -P ${CMAKE_CURRENT_SOURCE_DIR}/source_fingerprint.cmake)
set_tests_properties(BuildFingerprint.FollowsTheSourcesAndFlagsNotTheRestOfTheTree PROPERTIES LABELS unit TIMEOUT 60)
