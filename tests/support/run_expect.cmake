# Runs an executable and checks its exit code and output: the end-to-end tests of the apps
# (ehsa-sim, ehsa-hil). The run is bounded (120 s) so a hang fails instead of stalling ctest.
#   cmake -DEXE=<file> -DARGS=<a|b|c> -DEXPECT_CODE=<n> [-DEXPECT_STDERR=<regex>]
#         [-DEXPECT_STDOUT=<regex>] [-DFORBID_STDERR=<regex>] [-DEXPECT_FILE=<path>]
#         [-DFORBID_FILE=<path>] -P run_expect.cmake
# ARGS is "|"-separated so arguments may contain ';' and spaces.
string(REPLACE "|" ";" _args "${ARGS}")
if(DEFINED FORBID_FILE)
  file(REMOVE "${FORBID_FILE}")
endif()
execute_process(COMMAND "${EXE}" ${_args} TIMEOUT 120
                RESULT_VARIABLE _code OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
set(_ctx "command: ${EXE} ${_args}\nexit: ${_code}\nstdout:\n${_out}\nstderr:\n${_err}")
if(NOT "${_code}" STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "expected exit code ${EXPECT_CODE}\n${_ctx}")
endif()
if(DEFINED EXPECT_STDERR AND NOT _err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'\n${_ctx}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT _out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}'\n${_ctx}")
endif()
# A crash or an escaped exception must never be what the user sees.
foreach(_bad "terminate called" "Segmentation fault" "what\\(\\):" "Aborted")
  if(_err MATCHES "${_bad}")
    message(FATAL_ERROR "stderr shows a crash ('${_bad}')\n${_ctx}")
  endif()
endforeach()
if(DEFINED FORBID_STDERR AND _err MATCHES "${FORBID_STDERR}")
  message(FATAL_ERROR "stderr matches forbidden '${FORBID_STDERR}'\n${_ctx}")
endif()
if(DEFINED EXPECT_FILE AND NOT EXISTS "${EXPECT_FILE}")
  message(FATAL_ERROR "expected output file ${EXPECT_FILE} is missing\n${_ctx}")
endif()
if(DEFINED FORBID_FILE AND EXISTS "${FORBID_FILE}")
  message(FATAL_ERROR "a failed run left ${FORBID_FILE} behind\n${_ctx}")
endif()
