# Records the project version and the git commit so every output file can name the code
# that wrote it. The version is a compile-time constant (generated/sph/core/version.hpp);
# the commit is re-read on every build (cmake/GitCommit.cmake) into one generated source per
# library, so a binary never reports the commit of an older configure.
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
  ${CMAKE_BINARY_DIR}/generated/sph/core/version.hpp @ONLY)

# sph_add_git_commit_source(<target> <namespace>): <target> gets <namespace>::kGitCommit.
function(sph_add_git_commit_source target namespace)
  set(out "${CMAKE_BINARY_DIR}/generated/${target}_git_commit.cpp")
  set(args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${out} -DNAMESPACE=${namespace}
           -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake)
  execute_process(COMMAND ${CMAKE_COMMAND} ${args})   # so the source exists at generate time
  add_custom_target(${target}_git_commit
    COMMAND ${CMAKE_COMMAND} ${args}
    BYPRODUCTS ${out}
    COMMENT "Reading the git commit for ${target}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
  add_dependencies(${target} ${target}_git_commit)
endfunction()

# sph_add_source_fingerprint(<target> <namespace> <symbol> PATHS <path>...): <target> gets
# <namespace>::<symbol>, a hash of the files under PATHS (relative to the project root) and of
# the compiler and flags of this build (cmake/SourceFingerprint.cmake), re-read on every build.
# It names the code a binary runs, where kGitCommit names the commit it came from: a commit
# that changes no file under PATHS leaves it unchanged, and an uncommitted edit changes it
# (kGitCommit says only "-dirty").
function(sph_add_source_fingerprint target namespace symbol)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "PATHS")
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _config)
  # Everything besides the sources that sets the compiled code: the processor, the compiler,
  # the build type and its flags, the options that add flags (sanitizers) or code paths
  # (OpenMP, MPI), and the version of Eigen, whose headers are compiled into the solver. The
  # other libraries (HDF5, nlohmann-json, MPI) only carry data in and out.
  set(extra "${CMAKE_SYSTEM_PROCESSOR} | ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} | ${CMAKE_BUILD_TYPE} | "
            "${CMAKE_CXX_FLAGS} | ${CMAKE_CXX_FLAGS_${_config}} | sanitizers=${SPH_ENABLE_SANITIZERS} "
            "openmp=${SPH_ENABLE_OPENMP} mpi=${SPH_ENABLE_MPI} | Eigen ${Eigen3_VERSION}")
  string(REPLACE ";" "" extra "${extra}")
  list(JOIN arg_PATHS "|" paths)
  set(out "${CMAKE_BINARY_DIR}/generated/${target}_${symbol}.cpp")
  set(args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${out} -DNAMESPACE=${namespace} -DSYMBOL=${symbol}
           "-DPATHS=${paths}" "-DEXTRA=${extra}" -P ${PROJECT_SOURCE_DIR}/cmake/SourceFingerprint.cmake)
  execute_process(COMMAND ${CMAKE_COMMAND} ${args})   # so the source exists at generate time
  add_custom_target(${target}_${symbol}
    COMMAND ${CMAKE_COMMAND} ${args}
    BYPRODUCTS ${out}
    COMMENT "Hashing the sources of ${target}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
  add_dependencies(${target} ${target}_${symbol})
endfunction()
