# Ground simulation unit tests: motion (CVODE), safety referee, drive sequences, stereo, pose
# estimate. ground_bench is built here but run only by hand (docs/performance.md, "Ground").
include(GoogleTest)
file(GLOB RP_GROUND_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(rp_ground_sim_tests ${RP_GROUND_SIM_TEST_SOURCES})
target_link_libraries(rp_ground_sim_tests PRIVATE rp_ground GTest::gtest_main)
target_compile_definitions(rp_ground_sim_tests PRIVATE RP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rp_ground_sim_tests TEST_PREFIX "ground_sim." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS ground_sim)

add_executable(ground_bench ground_bench.cpp)
target_link_libraries(ground_bench PRIVATE rp_ground benchmark::benchmark)

# The `roverpil drive` command end to end (needs roverpil-cli built, as every full build does).
add_test(NAME ground_sim.drive_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drive_cli_test.sh $<TARGET_FILE:roverpil-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(ground_sim.drive_cli PROPERTIES LABELS ground_sim TIMEOUT 120)
