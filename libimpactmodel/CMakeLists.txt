# libimpactmodel: the spray-wall impact model. Two targets:
#  - impactmodel::core   static C++ library (namespace impactmodel): models, model files,
#                        fitting; used by impact-fit and the C++ tests. Links Eigen,
#                        nlohmann-json (io only) and SUNDIALS CVODE.
#  - impactmodel::impactmodel  shared library with the C API (include/impactmodel.h), the
#                        only exported symbols; SOVERSION = major version.
# It does not depend on libsph: outcome tables are read as CSV/JSON files.

set(IMPACTMODEL_VERSION_MAJOR ${PROJECT_VERSION_MAJOR})
set(IMPACTMODEL_VERSION_MINOR ${PROJECT_VERSION_MINOR})
set(IMPACTMODEL_VERSION_PATCH ${PROJECT_VERSION_PATCH})
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/impactmodel/version.hpp @ONLY)

add_library(impactmodel_core STATIC
  src/core/impact.cpp
  src/correlations/correlations.cpp
  src/model/model_spec.cpp
  src/model/model.cpp
  src/model/registry.cpp
  src/model/crown_rim_ode.cpp
  src/reference/bai_gosman_2002.cpp
  src/reference/orourke_amsden_2000.cpp
  src/reference/kuhnke_ahamed_2022.cpp
  src/reference/single_drop_correlations.cpp
  src/fitted/dropwall_fit.cpp
  src/io/model_file.cpp
  src/io/outcome_table.cpp
  src/io/sha256.cpp
  src/fit/levenberg_marquardt.cpp
  src/fit/fitter.cpp
)
add_library(impactmodel::core ALIAS impactmodel_core)
sph_add_git_commit_source(impactmodel_core impactmodel)
target_include_directories(impactmodel_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_compile_features(impactmodel_core PUBLIC cxx_std_20)
target_link_libraries(impactmodel_core
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunnonlinsolfixedpoint
          sph_warnings
  PUBLIC sph_sanitizers)
# Hidden by default so that only the C API leaves the shared library.
set_target_properties(impactmodel_core PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(impactmodel SHARED src/c_api.cpp)
add_library(impactmodel::impactmodel ALIAS impactmodel)
target_include_directories(impactmodel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(impactmodel PRIVATE impactmodel_core sph_warnings)
target_compile_definitions(impactmodel PRIVATE IM_BUILDING_LIBRARY)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(impactmodel PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/impactmodel.map)
  set_property(TARGET impactmodel APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/impactmodel.map)
endif()
set_target_properties(impactmodel PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
if(SPH_ENABLE_SANITIZERS)
  target_link_libraries(impactmodel PRIVATE sph_sanitizers)
endif()

if(IMPACTMODEL_ENABLE_FORTRAN)
  # The Fortran module: bind(C) interfaces to impactmodel.h, compiled into its own library.
  add_library(impactmodel_fortran STATIC fortran/impactmodel.f90)
  add_library(impactmodel::fortran ALIAS impactmodel_fortran)
  set_target_properties(impactmodel_fortran PROPERTIES EXPORT_NAME fortran)
  set_target_properties(impactmodel_fortran PROPERTIES
    Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran_modules)
  target_include_directories(impactmodel_fortran PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/fortran_modules>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/impactmodel/fortran>)
  target_link_libraries(impactmodel_fortran PUBLIC impactmodel)
endif()

add_executable(impact-fit apps/impact-fit/main.cpp)
target_link_libraries(impact-fit PRIVATE impactmodel_core nlohmann_json::nlohmann_json sph_warnings)
add_executable(impact-eval apps/impact-eval/main.cpp)
target_link_libraries(impact-eval PRIVATE impactmodel_core sph_warnings)

# The spray-loop example (C): every wall hit of a small Lagrangian spray through the C API.
add_executable(impactmodel_spray_loop examples/spray_loop.c)
set_target_properties(impactmodel_spray_loop PROPERTIES C_STANDARD 11 C_EXTENSIONS ON)
target_link_libraries(impactmodel_spray_loop PRIVATE impactmodel sph_warnings sph_sanitizers m)

# Throughput of the C API on one core (a program, not a test: timings are never asserted).
add_executable(impactmodel_batch_throughput bench/batch_throughput.c)
target_link_libraries(impactmodel_batch_throughput PRIVATE impactmodel sph_warnings)
# Every output of every family as raw bytes: `cmp` two builds' dumps to check that an
# optimisation left the results bit-identical (bench/ab_outputs.c says how).
add_executable(impactmodel_ab_outputs bench/ab_outputs.c)
target_link_libraries(impactmodel_ab_outputs PRIVATE impactmodel sph_warnings m)

# Installed package: find_package(impactmodel) gives impactmodel::impactmodel (C API) and,
# with Fortran, impactmodel::fortran; pkg-config: impactmodel.pc.
install(TARGETS impactmodel EXPORT impactmodelTargets COMPONENT impactmodel)
install(FILES include/impactmodel.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT impactmodel)
if(IMPACTMODEL_ENABLE_FORTRAN)
  install(TARGETS impactmodel_fortran EXPORT impactmodelTargets COMPONENT impactmodel)
  install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran_modules/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/impactmodel/fortran COMPONENT impactmodel)
endif()
install(TARGETS impact-fit impact-eval COMPONENT impactmodel)
install(EXPORT impactmodelTargets NAMESPACE impactmodel:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/impactmodel
  COMPONENT impactmodel)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/impactmodelConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/impactmodelConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/impactmodel)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/impactmodelConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/impactmodelConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/impactmodelConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/impactmodel COMPONENT impactmodel)
configure_file(cmake/impactmodel.pc.in ${CMAKE_CURRENT_BINARY_DIR}/impactmodel.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/impactmodel.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
  COMPONENT impactmodel)

if(SPH_BUILD_TESTS)
  enable_testing()  # this directory is added before the top level enables testing
  add_subdirectory(tests)
endif()
