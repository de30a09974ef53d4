# sph_write_if_changed(<file> <text>): writes <text> to <file> only when the file does not
# hold it already, so a generated source that did not change keeps its time stamp and
# recompiles nothing. Used by the script-mode generators (GitCommit.cmake,
# SourceFingerprint.cmake), which run on every build.
function(sph_write_if_changed file text)
  set(old "")
  if(EXISTS "${file}")
    file(READ "${file}" old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE "${file}" "${text}")
  endif()
endfunction()
