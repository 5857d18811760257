# Whole programs, end to end.
if(ROVERPIL_FLIGHT_TARGET)
  return()
endif()

# The same recorded cycles planned by the host build and by the PowerPC build under qemu-ppc:
# the JSON reports (clock off) must be byte-identical, so both targets made the same decisions.
# terrain | goal | tree | heuristic
set(RP_RECORDED_TERRAINS
  "flat|20,0|baseline|none"
  "random:cfa=0.10,slope=5,seed=3|20,0|baseline|none"
  "random:cfa=0.15,slope=12,seed=11|15,10|baseline|gradient"
  "rock:1.0@3,0|20,0|broad|none"
  "step:0.3@2.5|10,-5|deep|gradient")
set(i 0)
foreach(case_arg IN LISTS RP_RECORDED_TERRAINS)
  add_test(NAME integration.targets_agree_${i}
           COMMAND ${CMAKE_COMMAND}
             -DCLI=$<TARGET_FILE:roverpil-cli>
             -DHOST_CYCLE=$<TARGET_FILE:flight-cycle>
             -DPPC_CYCLE=${ROVERPIL_PPC_DIR}/flight/app/flight-cycle
             -DQEMU=${QEMU_PPC}
             -DCASE=${case_arg}
             -DWORK=${CMAKE_CURRENT_BINARY_DIR}/targets_agree_${i}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/targets_agree.cmake)
  math(EXPR i "${i} + 1")
endforeach()

# The CLI's promises from the flight issue.
add_test(NAME integration.plan_flat_json
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:roverpil-cli>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plan_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli.cmake)
