# libFuzzer harnesses (clang from Debian), a project of their own: the code under test is compiled
# again here with coverage and AddressSanitizer + UndefinedBehaviorSanitizer, from the same
# sources as the main build. The main build configures and builds this tree (tests/CMakeLists.txt)
# and ctest replays the seed corpora in corpus/ and runs each harness for a few seconds.
# Long runs by hand: docs/robustness.md.
cmake_minimum_required(VERSION 3.22)
project(roverpil_fuzz LANGUAGES C CXX)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(SANITIZE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
add_compile_options(-O1 -g ${SANITIZE})

find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode kinsol nvecserial sunmatrixdense sunlinsoldense)
include(${ROOT}/cmake/OpenCVModules.cmake)
rp_import_opencv(core imgproc imgcodecs)
find_path(CAPSTONE_INCLUDE_DIR capstone/capstone.h REQUIRED)
find_library(CAPSTONE_LIBRARY capstone REQUIRED)

# The code under test, grouped as the harnesses need it.
add_library(fz_codec STATIC ${ROOT}/interfaces/codec/messages.cpp)
target_include_directories(fz_codec PUBLIC ${ROOT})

file(GLOB FZ_FLIGHT_SOURCES CONFIGURE_DEPENDS ${ROOT}/flight/core/*.cpp ${ROOT}/flight/map/*.cpp
  ${ROOT}/flight/terrain/*.cpp ${ROOT}/flight/paths/*.cpp ${ROOT}/flight/ranking/*.cpp
  ${ROOT}/flight/ace/*.cpp ${ROOT}/flight/planner/*.cpp ${ROOT}/flight/math/*.cpp
  ${ROOT}/flight/learned/*.cpp)
add_library(fz_flight STATIC ${FZ_FLIGHT_SOURCES} ${ROOT}/flight/app/cycle_record.cpp)
target_include_directories(fz_flight PUBLIC ${ROOT} SYSTEM PUBLIC /usr/include/eigen3)
target_compile_options(fz_flight PUBLIC -ffp-contract=off)
target_compile_definitions(fz_flight PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MAX_STATIC_ALIGN_BYTES=0)

# The ground minus the run loop (the only part that needs DDS): readers, DEM loader and what
# they reach (a sequence step describes its maneuver with the motion model's geometry).
file(GLOB FZ_GROUND_SOURCES CONFIGURE_DEPENDS ${ROOT}/ground/terrain/*.cpp ${ROOT}/ground/rover/*.cpp
  ${ROOT}/ground/sensors/*.cpp ${ROOT}/ground/dynamics/*.cpp ${ROOT}/ground/sim/*.cpp
  ${ROOT}/ground/ops/*.cpp)
list(REMOVE_ITEM FZ_GROUND_SOURCES ${ROOT}/ground/ops/run.cpp)
add_library(fz_ground STATIC ${FZ_GROUND_SOURCES})
target_include_directories(fz_ground PUBLIC ${ROOT} SYSTEM PUBLIC /usr/include/eigen3)
target_link_libraries(fz_ground PUBLIC fz_codec yaml-cpp opencv_core opencv_imgproc opencv_imgcodecs
  nlohmann_json::nlohmann_json SUNDIALS::cvode SUNDIALS::kinsol SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)

# The decoder and the semantics (isa/semantics.cpp includes the isa/sem_*.cpp handlers).
set(FZ_ISA_SOURCES ${ROOT}/emulator/isa/decode.cpp ${ROOT}/emulator/isa/semantics.cpp)
add_library(fz_emulator STATIC ${FZ_ISA_SOURCES} ${ROOT}/emulator/mem/memory.cpp
  ${ROOT}/emulator/os/elf_loader.cpp)
target_include_directories(fz_emulator PUBLIC ${ROOT})
target_compile_options(fz_emulator PRIVATE -ffp-contract=off -frounding-math -fno-strict-aliasing)

function(rp_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

# Writes the binary seeds (frames, cycle records) of corpus/ from the real encoders; run by hand
# when a format changes: build/fuzz/make_seeds tests/fuzz/corpus
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE fz_flight fz_codec)
target_link_options(make_seeds PRIVATE -fsanitize=address,undefined)
rp_fuzzer(fuzz_codec fuzz_codec.cpp fz_codec)
rp_fuzzer(fuzz_cycle_record fuzz_cycle_record.cpp fz_flight fz_codec)
set(i 1)
foreach(reader scenario sequence suite campaign)
  rp_fuzzer(fuzz_${reader} fuzz_yaml_reader.cpp fz_ground)
  target_compile_definitions(fuzz_${reader} PRIVATE RP_FUZZ_READER=${i})
  math(EXPR i "${i} + 1")
endforeach()
rp_fuzzer(fuzz_elf fuzz_elf.cpp fz_emulator)
rp_fuzzer(fuzz_decoder fuzz_decoder.cpp fz_emulator ${CAPSTONE_LIBRARY})
target_include_directories(fuzz_decoder SYSTEM PRIVATE ${CAPSTONE_INCLUDE_DIR})
rp_fuzzer(fuzz_dem fuzz_dem.cpp fz_ground)
