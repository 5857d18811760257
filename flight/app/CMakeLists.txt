# The flight's edge: the recorded-cycle format, the JSON report and the flight-cycle program.
add_library(rp_flight_app STATIC cycle_record.cpp cycle_report.cpp)
target_link_libraries(rp_flight_app PUBLIC rp_flight)
add_executable(flight-cycle flight_cycle_main.cpp)
target_link_libraries(flight-cycle PRIVATE rp_flight_app)
