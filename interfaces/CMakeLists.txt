# codec/: the byte-order-explicit codec and the ground–flight messages (DDS-free; the flight links
# it on both targets). dds/: the IDL and the Cyclone DDS link (host only).
add_library(rp_codec INTERFACE)
target_include_directories(rp_codec INTERFACE ${PROJECT_SOURCE_DIR})

add_library(rp_messages STATIC codec/messages.cpp)
target_link_libraries(rp_messages PUBLIC rp_codec)

if(ROVERPIL_FLIGHT_TARGET)
  return()
endif()

find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET rp_dds_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/dds/roverpil.idl)
add_library(rp_link STATIC dds/link.cpp)
target_link_libraries(rp_link PUBLIC rp_messages rp_dds_types CycloneDDS::ddsc)
