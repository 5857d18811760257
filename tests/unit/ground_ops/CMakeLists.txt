add_executable(ground_ops_tests test_scenario.cpp test_campaign.cpp test_budget.cpp test_run_timing.cpp
                               test_figure_axes.cpp test_flight_process.cpp)
target_link_libraries(ground_ops_tests PRIVATE rp_ground GTest::gtest_main)
target_compile_definitions(ground_ops_tests PRIVATE ROVERPIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(ground_ops_tests TEST_PREFIX "ground_ops.")
