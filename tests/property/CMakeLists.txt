# Properties over many random cases (ACE against the ground's settled rover).
add_executable(property_tests test_ace_conservative.cpp)
target_link_libraries(property_tests PRIVATE rp_flight rp_ground GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(property_tests TEST_PREFIX "property." DISCOVERY_TIMEOUT 30)
