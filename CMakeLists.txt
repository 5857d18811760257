cmake_minimum_required(VERSION 3.22)
project(roverpil VERSION 0.1 LANGUAGES C CXX)

# Release with assertions on: the testbed's asserts guard invariants we want checked in every run.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

# Eigen is header-only; found by path so that the PowerPC cross build uses the same headers.
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
add_library(rp_eigen INTERFACE)
target_include_directories(rp_eigen SYSTEM INTERFACE ${EIGEN3_INCLUDE_DIR})

enable_testing()

if(ROVERPIL_FLIGHT_TARGET)
  # PowerPC 750 cross build: the flight software and its portable unit tests only.
  set(GTEST_SRC /usr/src/googletest)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(${GTEST_SRC} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  add_subdirectory(interfaces)
  add_subdirectory(flight)
  add_subdirectory(tests)
  return()
endif()

find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(cmake/OpenCVModules.cmake)
rp_import_opencv(core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

find_program(QEMU_PPC qemu-ppc REQUIRED)
set(ROVERPIL_PPC_DIR ${CMAKE_BINARY_DIR}/ppc)  # the PowerPC build tree (ExternalProject below)

add_subdirectory(interfaces)
add_subdirectory(flight)
add_subdirectory(ground)
if(EXISTS ${PROJECT_SOURCE_DIR}/emulator/CMakeLists.txt)
  add_subdirectory(emulator)
endif()
add_subdirectory(tools)
add_subdirectory(tests)

# The same flight sources built for the PowerPC 750, configured from this very tree.
include(ExternalProject)
ExternalProject_Add(flight_ppc
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${CMAKE_BINARY_DIR}/ppc
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/powerpc-750.cmake
             -DCMAKE_BUILD_TYPE=Release
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  USES_TERMINAL_BUILD ON)
