# rp::fm tests; include()d from tests/unit/flight/CMakeLists.txt (docs/flight-math.md).
#
# Both builds: fmath_dump, the hex dump of every function on a fixed sample set.
# Host only: test_fmath (GoogleTest, against glibc) and ppc750.fmath_dump_identical, which runs the
# host dump and the PowerPC dump under qemu-ppc -cpu 750 and requires byte-identical output.
add_executable(fmath_dump ${CMAKE_CURRENT_LIST_DIR}/fmath_dump.cpp)
target_link_libraries(fmath_dump PRIVATE rp_flight_math)
target_compile_options(fmath_dump PRIVATE -ffp-contract=off)

if(NOT ROVERPIL_FLIGHT_TARGET)
  add_executable(test_fmath ${CMAKE_CURRENT_LIST_DIR}/test_fmath.cpp)
  target_link_libraries(test_fmath PRIVATE rp_flight_math GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(test_fmath TEST_PREFIX "host.")

  add_test(NAME ppc750.fmath_dump_identical
           COMMAND ${CMAKE_COMMAND}
                   -DNAME=fmath_dump
                   -DCMD_A=$<TARGET_FILE:fmath_dump>
                   "-DCMD_B=${QEMU_PPC}|-cpu|750|${ROVERPIL_PPC_DIR}/tests/unit/flight/fmath_dump"
                   -DREQUIRE=${ROVERPIL_PPC_DIR}/tests/unit/flight/fmath_dump
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                   -P ${CMAKE_CURRENT_LIST_DIR}/compare_outputs.cmake)
  set_tests_properties(ppc750.fmath_dump_identical PROPERTIES TIMEOUT 120)
endif()
