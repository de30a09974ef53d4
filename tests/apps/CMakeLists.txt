# Drop-impact scenarios, the impact/batch readers and the sph-batch program (issue 4).
sph_add_test(impact_case_test LABELS unit SOURCES impact_case_test.cpp LIBS sph::io)
sph_add_test(impact_physics_test LABELS physics SOURCES impact_physics_test.cpp)
target_compile_definitions(impact_physics_test PRIVATE SPH_IMPACT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Quarter/half domains with mirror planes against the whole domain (issue 6).
sph_add_test(impact_symmetry_test LABELS physics COST 60 SOURCES impact_symmetry_test.cpp)
# The coarse 3-D dry wall (three runs of ~20 s: it starts first).
sph_add_test(impact_dry_3d_test LABELS physics COST 1000 SOURCES impact_dry_3d_test.cpp)
target_compile_definitions(impact_dry_3d_test PRIVATE SPH_IMPACT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# sph-batch end to end: failure isolation, resume, and (with MPI) 2 ranks against serial.
sph_add_test(sph_batch_test LABELS integration SOURCES sph_batch_test.cpp LIBS sph::io)
target_compile_definitions(sph_batch_test PRIVATE
  SPH_BATCH_EXE="$<TARGET_FILE:sph-batch>"
  SPH_BATCH_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases"
  SPH_BATCH_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
# The 2-rank test exists only when sph-batch is built with MPI.
if(SPH_ENABLE_MPI AND MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(sph_batch_test PRIVATE SPH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(sph_batch_test sph-batch)
# The crown measured again on a batch's snapshots needs sph_crown_remeasure of bench/.
if(SPH_BUILD_BENCH)
  target_compile_definitions(sph_batch_test PRIVATE SPH_CROWN_REMEASURE="$<TARGET_FILE:sph_crown_remeasure>")
  add_dependencies(sph_batch_test sph_crown_remeasure)
endif()

# The validation campaign's report generator end to end (issue 7): a tiny 2-D slice through
# sph-batch and bench/validation/campaign_report.py, and fixture tables whose pass/fail it must
# compute. The report needs python3 with numpy and matplotlib (scripts/install-deps.sh).
find_program(SPH_PYTHON3 NAMES python3 HINTS /usr/bin
  DOC "Python 3 with numpy and matplotlib for the report scripts in bench/validation")
sph_add_test(campaign_report_test LABELS integration SOURCES campaign_report_test.cpp LIBS sph::io impactmodel::core)

# sph-batch under the sanitizers: Open MPI's MPI_Init and MPI_Finalize leak a few kB in
# components it dlclose()s, whose frames the default (frame-pointer) unwinder cannot follow.
# With the full unwinder every such stack passes through an Open MPI library, so
# cmake/lsan_mpi.supp suppresses exactly those and LeakSanitizer stays on for the rest of the
# program. The tests that start sph-batch put this in front of its command line.
#
# intercept_tls_get_addr=0: the sanitizer runtime of GCC 12 (Debian 12) guesses that a dynamic
# TLS block carries glibc 2.19's header whenever its start is 16 bytes past a page boundary,
# and reads a size from the two words before it. glibc >= 2.25 has no such header. In
# sph-batch the block of libOpenCL (which hwloc's OpenCL plugin dlopen()s in MPI_Init) lands
# there, LeakSanitizer takes it to span 0x3b70-0x400004c72 and its tracer dies on signal 11
# at every exit (google/sanitizers #1322; with HWLOC_COMPONENTS=-opencl it does not).
# Without the interceptor LeakSanitizer stops scanning dynamic TLS blocks as roots: that can
# only add leak reports, never hide one, and static TLS (HDF5's error stack, libgomp's state)
# is still scanned.
if(SPH_ENABLE_SANITIZERS)
  set(sph_sanitizer_env "ASAN_OPTIONS=fast_unwind_on_malloc=0:intercept_tls_get_addr=0 LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/cmake/lsan_mpi.supp:print_suppressions=0 ")
else()
  set(sph_sanitizer_env "")
endif()
target_compile_definitions(sph_batch_test PRIVATE SPH_SANITIZER_ENV="${sph_sanitizer_env}")
target_compile_definitions(campaign_report_test PRIVATE SPH_SANITIZER_ENV="${sph_sanitizer_env}")
target_compile_definitions(campaign_report_test PRIVATE
  SPH_BATCH_EXE="$<TARGET_FILE:sph-batch>"
  SPH_PYTHON3="${SPH_PYTHON3}"
  SPH_CAMPAIGN_REPORT="${PROJECT_SOURCE_DIR}/bench/validation/campaign_report.py"
  SPH_CROWN_BASE_2D_REPORT="${PROJECT_SOURCE_DIR}/bench/validation/crown_base_2d/report.py"
  SPH_CAMPAIGN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs/campaign"
  SPH_IMPACT_BIN="$<TARGET_FILE_DIR:impact-fit>")
# The crown sheet's thickness and the crown base's jump condition from snapshots need the snapshot-to-CSV program of bench/.
if(SPH_BUILD_BENCH)
  target_compile_definitions(campaign_report_test PRIVATE
    SPH_SNAPSHOT_CSV="$<TARGET_FILE:sph_snapshot_csv>"
    SPH_SHEET_THICKNESS="${PROJECT_SOURCE_DIR}/bench/validation/sheet_thickness.py"
    SPH_CROWN_JUMP="${PROJECT_SOURCE_DIR}/bench/validation/crown_jump.py")
  add_dependencies(campaign_report_test sph_snapshot_csv)
endif()
# Section 9 of the report fits the impact model with impact-fit and maps it with impact-eval.
add_dependencies(campaign_report_test sph-batch impact-fit impact-eval)
