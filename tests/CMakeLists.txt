# GoogleTest suite, registered with CTest. Labels: unit, physics, integration, slow.
include(GoogleTest)

# sph_add_test(<name> LABELS <label>... SOURCES <file>... [LIBS <target>...])
# COST: a scheduling hint for ctest -j (higher starts first). A fresh build directory has no
# timing history, so the few minutes-long physics programs would otherwise start last and
# set the suite's wall time on their own.
function(sph_add_test name)
  cmake_parse_arguments(T "" "COST" "LABELS;SOURCES;LIBS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE sph::sph ${T_LIBS} GTest::gtest_main sph_warnings)
  target_compile_definitions(${name} PRIVATE
    SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One OpenMP thread per test process: ctest -j N already fills the cores, and an
  # oversubscribed OpenMP run waits at every barrier (a 2-D sessile test: 10 s alone, over
  # 15 min beside one other busy process). Tests that compare thread counts set them.
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" COST ${T_COST} ENVIRONMENT "OMP_NUM_THREADS=1"
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(libsph)
add_subdirectory(cli)
add_subdirectory(apps)
