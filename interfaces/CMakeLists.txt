# codec/: header-only, DDS-free message codec with explicit byte order (the flight links it).
add_library(rp_codec INTERFACE)
target_include_directories(rp_codec INTERFACE ${PROJECT_SOURCE_DIR})
