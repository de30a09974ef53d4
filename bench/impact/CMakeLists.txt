add_executable(sph_impact_bench impact_bench.cpp)
target_link_libraries(sph_impact_bench PRIVATE sph::sph sph_warnings)
