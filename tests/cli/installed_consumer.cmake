# cmake -P script behind the CTest test InstalledPackage.ConsumerProjectBuildsAndRuns:
#   1. cmake --install SPH_BUILD_DIR --prefix WORK_DIR/prefix
#   2. check the installed package names no path of the build or source tree
#   3. configure CONSUMER_SOURCE_DIR with CMAKE_PREFIX_PATH = that prefix only, build it
#   4. run it on CASE_FILE
# Any failing step stops the script with its full output.
foreach(var SPH_BUILD_DIR SPH_SOURCE_DIR CONSUMER_SOURCE_DIR WORK_DIR CASE_FILE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "installed_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    string(JOIN " " command ${ARGN})
    message(FATAL_ERROR "${what} failed (${rc}):\n${command}\n${out}")
  endif()
  message(STATUS "${what}: ok")
  if(what STREQUAL "run consumer")
    message("${out}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

run_step("install" ${CMAKE_COMMAND} --install ${SPH_BUILD_DIR} --prefix ${prefix} --config ${CONFIG})

# A relocatable package never points back into the tree it was built from.
file(GLOB_RECURSE package_files ${prefix}/*.cmake)
if(NOT package_files)
  message(FATAL_ERROR "no CMake package files installed under ${prefix}")
endif()
foreach(f IN LISTS package_files)
  file(READ ${f} text)
  foreach(tree ${SPH_BUILD_DIR} ${SPH_SOURCE_DIR})
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "installed ${f} names the build/source tree ${tree}")
    endif()
  endforeach()
endforeach()

set(generator_args)
if(GENERATOR)
  set(generator_args -G ${GENERATOR})
endif()
set(compiler_args)
if(CXX_COMPILER)
  set(compiler_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run_step("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${build} ${generator_args}
  ${compiler_args} -DCMAKE_BUILD_TYPE=${CONFIG} -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)

# It must have found the package just installed, not another copy.
file(STRINGS ${build}/CMakeCache.txt sph_dir REGEX "^sph_DIR:")
string(FIND "${sph_dir}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "consumer found sph elsewhere: ${sph_dir}")
endif()

run_step("build consumer" ${CMAKE_COMMAND} --build ${build} --config ${CONFIG})

find_program(consumer_exe sph_consumer PATHS ${build} ${build}/${CONFIG} NO_DEFAULT_PATH REQUIRED)
run_step("run consumer" ${consumer_exe} ${CASE_FILE} ${WORK_DIR}/out)
