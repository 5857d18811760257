# unit/ (per component), property/, differential/ (emulator vs qemu-ppc), integration/, regression/,
# benchmark/. The PowerPC cross build carries only the flight's portable unit tests.
if(ROVERPIL_FLIGHT_TARGET)
  add_subdirectory(unit/flight)
  add_subdirectory(unit/interfaces)
  return()
endif()
foreach(dir unit/flight unit/interfaces unit/ground unit/ground_sim unit/ground_ops differential property integration regression benchmark)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
