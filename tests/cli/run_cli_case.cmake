# One CLI test: runs the fipsph executable and checks its exit code and output.
#
#   cmake -DFIPSPH=<exe> -DWORK=<dir> -DARGS=<args joined by @@> -DEXPECT_RC=<n>
#         [-DEXPECT=<regex on stdout+stderr>] [-DREJECT=<regex that must not match>]
#         [-DMARKER=ON | -DFOREIGN=ON] -P run_cli_case.cmake
#
# With MARKER=ON, WORK/out is an earlier run folder (a fipsph manifest.yaml and a marker file);
# with FOREIGN=ON, a folder that is not one (the marker file only). Afterwards it must hold
# exactly that, unchanged, and no WORK/out.partial-* staging directory may be left behind (a
# failed or refused run must not touch an existing folder).
cmake_minimum_required(VERSION 3.20)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(marker_text "output of an earlier run")
set(manifest_text "# fipsph run manifest: written when the run starts, rewritten when it ends\nstatus: completed\n")
if(MARKER OR FOREIGN)
  file(WRITE "${WORK}/out/marker.txt" "${marker_text}")
endif()
if(MARKER)
  file(WRITE "${WORK}/out/manifest.yaml" "${manifest_text}")
endif()

string(REPLACE "@@" ";" args "${ARGS}")
if(DEFINED SET_ENV)
  string(FIND "${SET_ENV}" "=" eq)
  string(SUBSTRING "${SET_ENV}" 0 ${eq} env_name)
  math(EXPR value_start "${eq} + 1")
  string(SUBSTRING "${SET_ENV}" ${value_start} -1 env_value)
  set(ENV{${env_name}} "${env_value}")
endif()
execute_process(COMMAND "${FIPSPH}" ${args}
                WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
string(REPLACE "@@" " " shown "${ARGS}")

if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "fipsph ${shown}: exit code ${rc}, expected ${EXPECT_RC}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT AND NOT all MATCHES "${EXPECT}")
  message(FATAL_ERROR "fipsph ${shown}: output does not match '${EXPECT}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED REJECT AND all MATCHES "${REJECT}")
  message(FATAL_ERROR "fipsph ${shown}: output matches '${REJECT}' but must not\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(MARKER OR FOREIGN)
  file(GLOB entries RELATIVE "${WORK}/out" "${WORK}/out/*")
  list(SORT entries)
  set(expected "marker.txt")
  if(MARKER)
    set(expected "manifest.yaml;marker.txt")
  endif()
  if(NOT entries STREQUAL expected)
    message(FATAL_ERROR "fipsph ${shown}: ${WORK}/out changed, it now holds: ${entries}")
  endif()
  file(READ "${WORK}/out/marker.txt" now)
  if(NOT now STREQUAL marker_text)
    message(FATAL_ERROR "fipsph ${shown}: the marker file was modified")
  endif()
  file(GLOB staging "${WORK}/out.partial-*")
  if(staging)
    message(FATAL_ERROR "fipsph ${shown}: a staging directory was left behind: ${staging}")
  endif()
endif()
