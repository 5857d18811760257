# Runs two commands and fails unless their standard outputs are byte-identical.
#
#   cmake -DNAME=<label> -DCMD_A=<cmd|arg|...> -DCMD_B=<cmd|arg|...> -DWORK_DIR=<dir>
#         [-DREQUIRE=<file|file...>] -P compare_outputs.cmake
#
# REQUIRE lists files that must exist first (e.g. the cross-built binary), for a clear message.
# Arguments inside CMD_A/CMD_B are separated by '|' (a ';' would be split by add_test). Both
# outputs are kept as <WORK_DIR>/<NAME>.a.txt and <NAME>.b.txt for inspection.
foreach(var NAME CMD_A CMD_B WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "compare_outputs.cmake: -D${var}=... is required")
  endif()
endforeach()

string(REPLACE "|" ";" cmd_a "${CMD_A}")
string(REPLACE "|" ";" cmd_b "${CMD_B}")
set(out_a "${WORK_DIR}/${NAME}.a.txt")
set(out_b "${WORK_DIR}/${NAME}.b.txt")

string(REPLACE "|" ";" required "${REQUIRE}")
foreach(file IN LISTS required)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "${NAME}: ${file} does not exist (is the PowerPC tree built?)")
  endif()
endforeach()

foreach(side a b)
  execute_process(COMMAND ${cmd_${side}} OUTPUT_FILE "${out_${side}}" RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NAME}: '${cmd_${side}}' failed (${rc}): ${err}")
  endif()
endforeach()

file(SHA256 "${out_a}" hash_a)
file(SHA256 "${out_b}" hash_b)
file(SIZE "${out_a}" size_a)
file(SIZE "${out_b}" size_b)
if(NOT hash_a STREQUAL hash_b)
  set(detail "")
  find_program(DIFF_EXE diff)
  if(DIFF_EXE)
    execute_process(COMMAND ${DIFF_EXE} "${out_a}" "${out_b}" OUTPUT_VARIABLE detail)
    string(SUBSTRING "${detail}" 0 3000 detail)
  endif()
  message(FATAL_ERROR "${NAME}: outputs differ (${size_a} vs ${size_b} bytes)\n"
                      "  A: ${cmd_a}\n  B: ${cmd_b}\n${detail}")
endif()
message(STATUS "${NAME}: identical, ${size_a} bytes, sha256 ${hash_a}")
