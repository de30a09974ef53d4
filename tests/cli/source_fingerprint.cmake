# cmake/SourceFingerprint.cmake on a scratch tree (ctest: BuildFingerprint.*): the hash must
# change when a file under PATHS changes, appears or goes, or when the compiler settings
# (EXTRA) change, and stay the same when only a file outside PATHS changes (a docs commit
# must not orphan a case saved in progress) or when the script runs again on the same tree
# (the generated source is then not rewritten, so nothing recompiles).
#
#   cmake -DSCRIPT=<cmake/SourceFingerprint.cmake> -DWORK_DIR=<scratch> -P source_fingerprint.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/tree/src/sub" "${WORK_DIR}/tree/docs")
file(WRITE "${WORK_DIR}/tree/src/a.cpp" "int a = 1;\n")
file(WRITE "${WORK_DIR}/tree/src/sub/b.hpp" "#pragma once\n")
file(WRITE "${WORK_DIR}/tree/CMakeLists.txt" "project(x)\n")
file(WRITE "${WORK_DIR}/tree/docs/page.md" "# A page\n")
set(out "${WORK_DIR}/fingerprint.cpp")

function(fingerprint result extra)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK_DIR}/tree -DOUTPUT=${out} -DNAMESPACE=t
                          -DSYMBOL=kPrint "-DPATHS=src|CMakeLists.txt" "-DEXTRA=${extra}" -P ${SCRIPT}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "SourceFingerprint.cmake failed (${rc}): ${err}")
  endif()
  file(READ "${out}" text)
  if(NOT text MATCHES "kPrint = \"([0-9a-f]+)\"")
    message(FATAL_ERROR "no fingerprint in ${out}:\n${text}")
  endif()
  string(LENGTH "${CMAKE_MATCH_1}" n)
  if(NOT n EQUAL 16)
    message(FATAL_ERROR "fingerprint '${CMAKE_MATCH_1}' has ${n} hex digits, not 16")
  endif()
  set(${result} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

function(expect what a op b)
  if(op STREQUAL "same" AND NOT a STREQUAL b)
    message(FATAL_ERROR "${what}: the fingerprint changed (${a} -> ${b})")
  elseif(op STREQUAL "differs" AND a STREQUAL b)
    message(FATAL_ERROR "${what}: the fingerprint stayed ${a}")
  endif()
  message(STATUS "${what}: ${a} -> ${b} (${op}, as expected)")
endfunction()

fingerprint(base "GNU 12 -O3")
file(TIMESTAMP "${out}" stamp "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
fingerprint(again "GNU 12 -O3")
expect("the same tree again" ${base} same ${again})
file(TIMESTAMP "${out}" stamp2 "%s")
if(NOT stamp STREQUAL stamp2)
  message(FATAL_ERROR "the generated source was rewritten although its text did not change")
endif()

file(WRITE "${WORK_DIR}/tree/docs/page.md" "# A page, edited\n")
fingerprint(docs "GNU 12 -O3")
expect("a file outside PATHS edited" ${base} same ${docs})

file(WRITE "${WORK_DIR}/tree/src/sub/b.hpp" "#pragma once\nint b();\n")
fingerprint(edited "GNU 12 -O3")
expect("a header under a PATHS folder edited" ${base} differs ${edited})

file(WRITE "${WORK_DIR}/tree/src/sub/c.cpp" "int c() { return 0; }\n")
fingerprint(added "GNU 12 -O3")
expect("a source added under PATHS" ${edited} differs ${added})

file(REMOVE "${WORK_DIR}/tree/src/sub/c.cpp")
fingerprint(removed "GNU 12 -O3")
expect("the added source removed again" ${edited} same ${removed})

file(RENAME "${WORK_DIR}/tree/src/a.cpp" "${WORK_DIR}/tree/src/a2.cpp")
fingerprint(renamed "GNU 12 -O3")
expect("a source renamed" ${edited} differs ${renamed})
file(RENAME "${WORK_DIR}/tree/src/a2.cpp" "${WORK_DIR}/tree/src/a.cpp")

file(WRITE "${WORK_DIR}/tree/CMakeLists.txt" "project(x CXX)\n")
fingerprint(listed "GNU 12 -O3")
expect("a single file named in PATHS edited" ${edited} differs ${listed})

fingerprint(flags "GNU 12 -O2")
expect("the compiler flags changed" ${listed} differs ${flags})
