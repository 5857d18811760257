# The flight's edge: the recorded-cycle format, the JSON report, the main loop over its port, and
# the two programs built for both targets: flight-cycle (one recorded cycle) and flight-nav (the
# flight software proper: frames in on fd 3, commands out on fd 4).
add_library(rp_flight_app STATIC cycle_record.cpp cycle_report.cpp flight_loop.cpp)
target_link_libraries(rp_flight_app PUBLIC rp_flight rp_messages)
add_executable(flight-cycle flight_cycle_main.cpp)
target_link_libraries(flight-cycle PRIVATE rp_flight_app)
add_executable(flight-nav flight_main.cpp)
target_link_libraries(flight-nav PRIVATE rp_flight_app)
