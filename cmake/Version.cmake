# Records the project version and the git commit so every output file can name the code
# that wrote it. The commit is read at configure time; "unknown" outside a git checkout.
find_package(Git QUIET)
set(SPH_GIT_COMMIT "unknown")
if(GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    OUTPUT_VARIABLE SPH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
    RESULT_VARIABLE _sph_git_rc)
  if(NOT _sph_git_rc EQUAL 0 OR SPH_GIT_COMMIT STREQUAL "")
    set(SPH_GIT_COMMIT "unknown")
  else()
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE _sph_dirty ERROR_QUIET)
    if(NOT _sph_dirty STREQUAL "")
      string(APPEND SPH_GIT_COMMIT "-dirty")
    endif()
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
  ${CMAKE_BINARY_DIR}/generated/sph/core/version.hpp @ONLY)
