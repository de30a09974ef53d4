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
install(TARGETS sph-batch)
