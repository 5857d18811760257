# unit/ (per component), property/, differential/ (emulator vs qemu-ppc), integration/, regression/.
foreach(dir unit/flight unit/ground differential property integration regression benchmark)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
