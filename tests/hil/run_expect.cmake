# Runs ehsa-hil and checks its exit code and output (end-to-end exit-code tests).
#   cmake -DEXE=<file> -DARGS=<a|b|c> -DEXPECT_CODE=<n> [-DEXPECT_STDERR=<regex>]
#         [-DEXPECT_STDOUT=<regex>] -P run_expect.cmake
# ARGS is "|"-separated so arguments may contain ';' and spaces.
string(REPLACE "|" ";" _args "${ARGS}")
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
foreach(_bad "terminate called" "Segmentation fault" "what\\(\\):" "Aborted" "internal error")
  if(_err MATCHES "${_bad}")
    message(FATAL_ERROR "stderr shows a crash ('${_bad}')\n${_ctx}")
  endif()
endforeach()
