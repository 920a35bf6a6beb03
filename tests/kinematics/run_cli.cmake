# Runs one armbench command and checks its exit status, the first line of stdout and stderr.
# -DBIN=<armbench> -DARGS=<arguments separated by |> -DEXPECT_RC=<n|nonzero> [-DFIRST_LINE=<regex>] [-DSTDERR=<regex>]
# [-DSTDOUT_EMPTY=1]
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND ${BIN} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if((EXPECT_RC STREQUAL "nonzero" AND rc EQUAL 0) OR (NOT EXPECT_RC STREQUAL "nonzero" AND NOT rc STREQUAL EXPECT_RC))
  message(FATAL_ERROR "exit status ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
endif()
string(REGEX REPLACE "\n.*" "" first "${out}")
if(DEFINED FIRST_LINE AND NOT first MATCHES "${FIRST_LINE}")
  message(FATAL_ERROR "first line '${first}' does not match '${FIRST_LINE}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED STDERR AND NOT err MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr '${err}' does not match '${STDERR}'")
endif()
if(STDOUT_EMPTY AND NOT out STREQUAL "")
  message(FATAL_ERROR "stdout should be empty, got '${out}'")
endif()
