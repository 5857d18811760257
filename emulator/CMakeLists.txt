# The RAD750 emulator (docs/emulator.md): PowerPC 750 ISS, timing model, ELF loader, Linux layer.
# Host build only. Include root is the repository root: #include "emulator/isa/decode.hpp".
set(RP_REPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)

find_package(PkgConfig QUIET)
find_path(CAPSTONE_INCLUDE_DIR capstone/capstone.h REQUIRED)
find_library(CAPSTONE_LIBRARY capstone REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(rp_emulator STATIC
  mem/memory.cpp
  isa/decode.cpp
  isa/semantics.cpp  # includes isa/sem_*.cpp (one unit: the threaded forms inline the handlers)
  os/elf_loader.cpp
  os/linux.cpp
  os/linux_fs.cpp
  timing/latency_table.cpp
  timing/profile.cpp
  timing/model.cpp
  core/emulator.cpp
  core/function_profile.cpp
  core/stats_json.cpp
  bench/bench.cpp
  pil/pil_bridge.cpp)
target_include_directories(rp_emulator PUBLIC ${RP_REPO_ROOT})
target_include_directories(rp_emulator SYSTEM PRIVATE ${CAPSTONE_INCLUDE_DIR})
target_link_libraries(rp_emulator PRIVATE ${CAPSTONE_LIBRARY} PUBLIC nlohmann_json::nlohmann_json rp_link)
# The emulator's own arithmetic must not be contracted into FMAs, nor moved across the MXCSR
# rounding-mode changes (-frounding-math): guest FP results depend on both.
target_compile_options(rp_emulator PRIVATE -ffp-contract=off -frounding-math -fno-strict-aliasing)
target_compile_definitions(rp_emulator PRIVATE
  RP_PROFILE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/timing/profiles"
  RP_QEMU_PPC="${QEMU_PPC}"
  RP_PINNED_DIR="${RP_REPO_ROOT}/tests/differential/pinned")
# The hot loop is the product: optimise it even in a debug configuration of the rest.
set_source_files_properties(core/emulator.cpp isa/semantics.cpp timing/model.cpp
  PROPERTIES COMPILE_OPTIONS "-O2")
