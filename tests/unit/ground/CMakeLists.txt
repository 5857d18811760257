# Ground unit tests: terrain generators and the CFA model; rover settling.
include(GoogleTest)
file(GLOB RP_GROUND_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(rp_ground_tests ${RP_GROUND_TEST_SOURCES})
target_link_libraries(rp_ground_tests PRIVATE rp_ground GTest::gtest_main)
gtest_discover_tests(rp_ground_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ground)
