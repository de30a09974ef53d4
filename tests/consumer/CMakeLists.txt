# A separate project that uses the installed sph package the way a user would. Built and
# run by the CTest test InstalledPackage.ConsumerProjectBuildsAndRuns
# (tests/cli/installed_consumer.cmake); by hand:
#
#   cmake --install build/release --prefix /tmp/sph
#   cmake -S tests/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/tmp/sph
#   cmake --build /tmp/consumer && /tmp/consumer/sph_consumer data/cases/hydrostatic_tank_2d.json /tmp/consumer/out
#
# CXX only on purpose: a consumer need not enable C for the package's dependencies.
cmake_minimum_required(VERSION 3.25)
project(sph_consumer LANGUAGES CXX)

find_package(sph REQUIRED)

add_executable(sph_consumer main.cpp)
target_link_libraries(sph_consumer PRIVATE sph::sph sph::io)
