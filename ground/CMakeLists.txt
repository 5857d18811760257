# The ground simulator: terrain, rover model, dynamics, sensors, referee, scenario runner.
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode kinsol nvecserial sunmatrixdense sunlinsoldense)
file(GLOB RP_GROUND_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/terrain/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rover/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sensors/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dynamics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ops/*.cpp)
add_library(rp_ground STATIC ${RP_GROUND_SOURCES})
target_include_directories(rp_ground PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rp_ground
  PUBLIC rp_codec rp_link rp_eigen opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp
  PRIVATE nlohmann_json::nlohmann_json
          SUNDIALS::cvode SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
