add_executable(interfaces_unit_tests test_messages.cpp)
target_link_libraries(interfaces_unit_tests PRIVATE rp_messages GTest::gtest_main)
if(ROVERPIL_FLIGHT_TARGET)
  return()
endif()
include(GoogleTest)
gtest_discover_tests(interfaces_unit_tests TEST_PREFIX "host.")
add_test(NAME ppc750.interfaces_unit_tests
         COMMAND ${QEMU_PPC} -cpu 750 ${ROVERPIL_PPC_DIR}/tests/unit/interfaces/interfaces_unit_tests)

add_executable(link_tests test_link.cpp)
target_link_libraries(link_tests PRIVATE rp_link GTest::gtest_main)
gtest_discover_tests(link_tests TEST_PREFIX "link.")

# Run by hand, never by ctest (docs/performance.md, "A faster ground, fourth step").
add_executable(link_bench link_bench.cpp)
target_link_libraries(link_bench PRIVATE rp_link benchmark::benchmark)
