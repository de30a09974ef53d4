add_executable(sph_throughput_bench throughput_bench.cpp)
target_link_libraries(sph_throughput_bench PRIVATE sph::sph benchmark::benchmark sph_warnings)
