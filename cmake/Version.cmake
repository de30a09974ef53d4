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
