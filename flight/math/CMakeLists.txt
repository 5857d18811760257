# Flight elementary functions (docs/flight-math.md). Built the same way for the host and the
# PowerPC 750: -ffp-contract=off keeps GCC from fusing a*b+c into fmadd/FMA, which would change
# the rounding on one target and not the other.
add_library(rp_flight_math STATIC fmath.cpp)
target_include_directories(rp_flight_math PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(rp_flight_math PRIVATE -ffp-contract=off)
