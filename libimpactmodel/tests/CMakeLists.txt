# libimpactmodel's tests: GoogleTest registered with CTest under the prefix "impactmodel."
# (run them with `ctest -R '^impactmodel\.'`), plus the C and Fortran
# consumers. Labels: unit, physics, integration.
include(GoogleTest)

# im_add_test(<name> LABELS <label>... SOURCES <file>... [LIBS <target>...])
function(im_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE impactmodel_core ${T_LIBS} GTest::gtest_main sph_warnings)
  target_compile_definitions(${name} PRIVATE
    IM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data" IM_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    IM_PROJECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One label per test (gtest_discover_tests splits a list); every name starts "impactmodel.".
  gtest_discover_tests(${name} TEST_PREFIX "impactmodel."
    PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

im_add_test(impactmodel_core_test LABELS unit SOURCES
  core/groups_test.cpp
  core/sampling_test.cpp
  correlations/correlations_test.cpp)
im_add_test(impactmodel_reference_test LABELS physics SOURCES
  reference/bai_gosman_2002_test.cpp
  reference/orourke_amsden_2000_test.cpp
  reference/kuhnke_ahamed_2022_test.cpp
  reference/single_drop_correlations_test.cpp
  fitted/dropwall_fit_test.cpp)
im_add_test(impactmodel_io_test LABELS unit SOURCES io/model_file_test.cpp)

# The C consumer, compiled as C against the shared library's header only.
add_executable(impactmodel_c_consumer c/consumer.c)
set_target_properties(impactmodel_c_consumer PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(impactmodel_c_consumer PRIVATE impactmodel sph_warnings sph_sanitizers m)
add_test(NAME impactmodel.CConsumer.CompiledAsCUsesEveryEntryPoint COMMAND impactmodel_c_consumer
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(impactmodel.CConsumer.CompiledAsCUsesEveryEntryPoint PROPERTIES LABELS integration)

im_add_test(impactmodel_capi_test LABELS integration SOURCES capi/threads_test.cpp capi/batch_equals_single_test.cpp
  LIBS impactmodel)

if(IMPACTMODEL_ENABLE_FORTRAN)
  add_executable(impactmodel_fortran_consumer fortran/consumer.f90)
  target_link_libraries(impactmodel_fortran_consumer PRIVATE impactmodel_fortran sph_sanitizers)
  add_test(NAME impactmodel.FortranConsumer.BindCInterfacesEvaluateAndSample COMMAND impactmodel_fortran_consumer)
  set_tests_properties(impactmodel.FortranConsumer.BindCInterfacesEvaluateAndSample PROPERTIES
    LABELS integration)
endif()
im_add_test(impactmodel_fit_test LABELS physics SOURCES fit/fit_recovery_test.cpp LIBS nlohmann_json::nlohmann_json)
# The fit on the solver's real default batch (2-D, committed under data/outcomes/) and the
# committed model file fitted from it.
im_add_test(impactmodel_real_table_fit_test LABELS physics SOURCES fit/real_table_fit_test.cpp
  LIBS nlohmann_json::nlohmann_json)

# impact-fit on the synthetic tables (CSV, then JSON with time series), and on a bad table.
add_executable(impactmodel_write_synthetic fit/write_synthetic.cpp)
target_link_libraries(impactmodel_write_synthetic PRIVATE impactmodel_core sph_warnings)
set(synth_dir ${CMAKE_CURRENT_BINARY_DIR}/synthetic)
file(MAKE_DIRECTORY ${synth_dir})
add_test(NAME impactmodel.ImpactFit.SyntheticTablesAreWritten COMMAND impactmodel_write_synthetic ${synth_dir})
set_tests_properties(impactmodel.ImpactFit.SyntheticTablesAreWritten PROPERTIES FIXTURES_SETUP im_synthetic LABELS integration)
add_test(NAME impactmodel.ImpactFit.FitsCsvAndJsonTablesAndVerifiesTheModelFile
  COMMAND impact-fit ${synth_dir}/synthetic_outcomes.csv ${synth_dir}/synthetic_outcomes.json
          -o ${synth_dir}/fitted.json --folds 3 --report ${synth_dir}/fit_report.txt)
set_tests_properties(impactmodel.ImpactFit.FitsCsvAndJsonTablesAndVerifiesTheModelFile PROPERTIES
  FIXTURES_REQUIRED im_synthetic FIXTURES_SETUP im_fitted LABELS integration
  PASS_REGULAR_EXPRESSION "check points verified")
add_test(NAME impactmodel.ImpactFit.RealTwoDimensionalBatchFitsWithFallbacksAndVerifiesTheModelFile
  COMMAND impact-fit ${PROJECT_SOURCE_DIR}/data/outcomes/default_impacts_2d/outcomes.json
          -o ${synth_dir}/default_2d.json --folds 7)
set_tests_properties(impactmodel.ImpactFit.RealTwoDimensionalBatchFitsWithFallbacksAndVerifiesTheModelFile PROPERTIES
  FIXTURES_REQUIRED im_synthetic LABELS integration
  PASS_REGULAR_EXPRESSION "beta_max: NOT FITTED on 3 points; constraint violation: beta_max.A0 = .*check points verified")
add_test(NAME impactmodel.ImpactFit.TruncatedTableIsRefusedNamingTheRow
  COMMAND impact-fit ${synth_dir}/bad_outcomes.csv -o ${synth_dir}/never.json)
set_tests_properties(impactmodel.ImpactFit.TruncatedTableIsRefusedNamingTheRow PROPERTIES
  FIXTURES_REQUIRED im_synthetic LABELS integration WILL_FAIL TRUE)

# The installed package, used by C, C++ and Fortran consumers outside this build (not with
# sanitizers: the consumers are built without them and could not load the instrumented library).
if(NOT SPH_ENABLE_SANITIZERS)
add_test(NAME impactmodel.InstalledPackage.CCxxAndFortranConsumersBuildAndRun
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_consumer -DWITH_FORTRAN=${IMPACTMODEL_ENABLE_FORTRAN}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_consumer.cmake)
set_tests_properties(impactmodel.InstalledPackage.CCxxAndFortranConsumersBuildAndRun PROPERTIES LABELS integration)
endif()

# impact-eval on the model impact-fit wrote, and on a reference model with children.
add_test(NAME impactmodel.ImpactEval.EvaluatesTheFittedModelFileAfterVerifyingIt
  COMMAND impact-eval ${synth_dir}/fitted.json --verify --set D0=0.002,U=3,rho=998,mu=1e-3,sigma=0.0728,h_f=2e-4)
set_tests_properties(impactmodel.ImpactEval.EvaluatesTheFittedModelFileAfterVerifyingIt PROPERTIES
  FIXTURES_REQUIRED im_fitted LABELS integration PASS_REGULAR_EXPRESSION "0,0,(crown|splash|deposition),")
add_test(NAME impactmodel.ImpactEval.SplashesBaiGosmanAboveCriticalWeberAndPrintsChildren
  COMMAND impact-eval bai-gosman-2002 --set D0=0.002,U=6,rho=998,mu=1e-3,sigma=0.0728 --children 3 --seed 7)
set_tests_properties(impactmodel.ImpactEval.SplashesBaiGosmanAboveCriticalWeberAndPrintsChildren PROPERTIES
  LABELS integration PASS_REGULAR_EXPRESSION "0,0,splash,.*# child 0.0: d=")

# The spray-loop example runs and reports splashing and film deposition.
add_test(NAME impactmodel.SprayLoopExample.SendsParcelsAtAWetWallAndReportsRegimes COMMAND impactmodel_spray_loop kuhnke-ahamed-2022)
set_tests_properties(impactmodel.SprayLoopExample.SendsParcelsAtAWetWallAndReportsRegimes PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "wall hits")
