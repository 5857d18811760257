# The flight software: portable C++17 + Eigen, no OS, no DDS, no heap inside a cycle.
# Built twice from the same sources: for the host and (cmake/powerpc-750.cmake) for the PowerPC 750.
add_subdirectory(math)

file(GLOB RP_FLIGHT_SOURCES CONFIGURE_DEPENDS
  core/*.cpp map/*.cpp terrain/*.cpp paths/*.cpp ranking/*.cpp ace/*.cpp planner/*.cpp
  learned/*.cpp)
add_library(rp_flight STATIC ${RP_FLIGHT_SOURCES})
target_include_directories(rp_flight PUBLIC ${PROJECT_SOURCE_DIR})
# Same decisions on both targets: no fused multiply-add contraction, no SIMD reductions whose
# summation order differs from the PowerPC's scalar code, no aligned-storage layout differences.
target_compile_options(rp_flight PUBLIC -ffp-contract=off -fno-fast-math)
target_compile_definitions(rp_flight PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MAX_STATIC_ALIGN_BYTES=0)
target_link_libraries(rp_flight PUBLIC rp_flight_math rp_codec rp_messages rp_eigen)

add_subdirectory(app)
