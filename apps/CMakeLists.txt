# The programs: thin mains that parse arguments and call the libraries.
add_executable(sph-run sph-run/main.cpp sph-run/progress.cpp)
target_link_libraries(sph-run PRIVATE sph::io sph::sph sph_warnings)
install(TARGETS sph-run)

# sph-batch: many impacts, outcome tables; MPI when found (SPH_ENABLE_MPI and MPI present).
add_executable(sph-batch sph-batch/main.cpp sph-batch/records.cpp sph-batch/case_checkpoint.cpp sph-run/progress.cpp)
target_link_libraries(sph-batch PRIVATE sph::io sph::sph sph_warnings)
if(SPH_ENABLE_MPI AND MPI_CXX_FOUND)
  target_link_libraries(sph-batch PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sph-batch PRIVATE SPH_BATCH_WITH_MPI)
endif()
# A case saved in progress is finished only by a build of the same code (case_checkpoint.hpp):
# the fingerprint hashes every source compiled into sph-batch and the compiler settings.
sph_add_source_fingerprint(sph-batch sph::app kBuildFingerprint
  PATHS CMakeLists.txt cmake libsph data/calibration apps/CMakeLists.txt apps/sph-batch apps/sph-run/progress.cpp
        apps/sph-run/progress.hpp apps/sph-run/threads.hpp)
install(TARGETS sph-batch)
