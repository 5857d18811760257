# unit/ (per component), property/, differential/ (emulator vs qemu-ppc), integration/, regression/,
# benchmark/. The PowerPC cross build carries only the flight's portable unit tests.
if(ROVERPIL_FLIGHT_TARGET)
  add_subdirectory(unit/flight)
  add_subdirectory(unit/interfaces)
  return()
endif()
foreach(dir unit/flight unit/interfaces unit/ground unit/ground_sim unit/ground_ops differential property integration regression benchmark)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# libFuzzer harnesses (tests/fuzz): a clang + sanitizer build of their own, beside this one. Each
# ctest entry replays the harness's seed corpus and then fuzzes for 3 seconds, so a regression in
# a reader, decoder or loader shows in CI (long runs: docs/robustness.md).
find_program(RP_CLANGXX clang++)
find_program(RP_CLANG clang)
if(RP_CLANGXX AND RP_CLANG)
  include(ExternalProject)
  ExternalProject_Add(fuzz_harnesses
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz
    BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz
    CMAKE_ARGS -DCMAKE_C_COMPILER=${RP_CLANG} -DCMAKE_CXX_COMPILER=${RP_CLANGXX}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  foreach(h codec cycle_record scenario sequence suite campaign elf decoder dem)
    add_test(NAME fuzz.${h}
             COMMAND sh -c "rm -rf \"$0\" && \"$1\" \"$2\" \"$3\" \"$0\" 3 ${h}"
                     ${CMAKE_CURRENT_BINARY_DIR}/fuzz_ci/${h}
                     ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzzers.sh ${CMAKE_BINARY_DIR}/fuzz
                     ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
    set_tests_properties(fuzz.${h} PROPERTIES TIMEOUT 120 RESOURCE_LOCK libfuzzer)
  endforeach()
else()
  message(WARNING "clang not found: the fuzz harnesses (tests/fuzz) are not built; ./roverpil setup installs it")
endif()
