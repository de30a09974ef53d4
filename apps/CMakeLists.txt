# The programs: thin mains that parse arguments and call the libraries.
add_executable(sph-run sph-run/main.cpp sph-run/progress.cpp)
target_link_libraries(sph-run PRIVATE sph::io sph::sph sph_warnings)
install(TARGETS sph-run)
