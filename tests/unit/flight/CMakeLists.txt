# Flight unit tests. The portable ones are built for the host and for the PowerPC 750; in CI the
# PowerPC build runs under qemu-ppc -cpu 750, so an endianness or alignment bug fails here.
add_executable(flight_unit_tests
  test_heightmap.cpp test_ace.cpp test_paths.cpp test_cost_to_go.cpp test_planner.cpp
  test_zones.cpp test_learned.cpp)
target_include_directories(flight_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(flight_unit_tests PRIVATE ROVERPIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flight_unit_tests PRIVATE rp_flight_app GTest::gtest_main)

include(${CMAKE_CURRENT_SOURCE_DIR}/fmath.cmake OPTIONAL)

if(ROVERPIL_FLIGHT_TARGET)
  return()
endif()

# Any model against its golden file (the smoke test's freshly trained one).
add_executable(learned_golden learned_golden_main.cpp)
target_include_directories(learned_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(learned_golden PRIVATE rp_flight_app)

include(GoogleTest)
gtest_discover_tests(flight_unit_tests TEST_PREFIX "host.")

# Host-only: checks against OpenCV (never linked into the flight).
add_executable(flight_host_tests test_gradient_opencv.cpp)
target_include_directories(flight_host_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flight_host_tests PRIVATE rp_flight GTest::gtest_main opencv_core opencv_imgproc)
gtest_discover_tests(flight_host_tests TEST_PREFIX "host.")

add_test(NAME ppc750.flight_unit_tests
         COMMAND ${QEMU_PPC} -cpu 750 ${ROVERPIL_PPC_DIR}/tests/unit/flight/flight_unit_tests)
