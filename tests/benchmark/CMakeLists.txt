# Benchmarks: built with everything, run by `roverpil bench`, never by ctest.
if(ROVERPIL_FLIGHT_TARGET)
  return()
endif()
add_executable(flight_bench flight_bench.cpp)
target_link_libraries(flight_bench PRIVATE rp_flight rp_ground benchmark::benchmark)
