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
  "step:0.3@2.5|10,-5|deep|gradient"
  "random:cfa=0.15,slope=12,seed=11|15,10|baseline|learned")
set(i 0)
foreach(case_arg IN LISTS RP_RECORDED_TERRAINS)
  add_test(NAME integration.targets_agree_${i}
           COMMAND ${CMAKE_COMMAND}
             -DCLI=$<TARGET_FILE:roverpil-cli>
             -DHOST_CYCLE=$<TARGET_FILE:flight-cycle>
             -DPPC_CYCLE=${ROVERPIL_PPC_DIR}/flight/app/flight-cycle
             -DQEMU=${QEMU_PPC}
             -DCASE=${case_arg}
             -DMODEL=${PROJECT_SOURCE_DIR}/flight/learned/model/unet3.rplh
             -DWORK=${CMAKE_CURRENT_BINARY_DIR}/targets_agree_${i}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/targets_agree.cmake)
  math(EXPR i "${i} + 1")
endforeach()

# The CLI's promises from the flight issue.
add_test(NAME integration.plan_flat_json
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:roverpil-cli>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plan_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli.cmake)

# flight-nav, the flight's main program, closed-loop through its fd port: the host build and the
# PowerPC build under qemu-ppc must issue identical commands (hex-exact) for the same frames.
add_executable(flight_nav_harness flight_nav_harness.cpp)
target_link_libraries(flight_nav_harness PRIVATE rp_flight_app rp_ground)
add_test(NAME integration.flight_nav_targets_agree
         COMMAND ${CMAKE_COMMAND}
           -DHARNESS=$<TARGET_FILE:flight_nav_harness>
           -DHOST_NAV=$<TARGET_FILE:flight-nav>
           -DPPC_NAV=${ROVERPIL_PPC_DIR}/flight/app/flight-nav
           -DQEMU=${QEMU_PPC}
           -DWORK=${CMAKE_CURRENT_BINARY_DIR}/flight_nav
           -P ${CMAKE_CURRENT_SOURCE_DIR}/flight_nav_agree.cmake)

# roverpil run, native flight over DDS: goal reached, determinism, malformed input, killed flight.
add_test(NAME integration.run_native
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.sh $<TARGET_FILE:roverpil-cli>
                 ${PROJECT_SOURCE_DIR}/scenarios/demo.yaml ${CMAKE_CURRENT_BINARY_DIR}/run_native)
set_tests_properties(integration.run_native PROPERTIES TIMEOUT 300)

# The regression suite, native flight, as CI runs it; JUnit XML written beside.
add_test(NAME integration.sequence_steps
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sequence_cli.sh $<TARGET_FILE:roverpil-cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sequence_steps)
set_tests_properties(integration.sequence_steps PROPERTIES TIMEOUT 300)

add_test(NAME integration.campaign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_cli.sh $<TARGET_FILE:roverpil-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign)
set_tests_properties(integration.campaign PROPERTIES TIMEOUT 300)
# Issue 11: SIGKILL a trial and the campaign, resume, byte-identical results; progress on stderr.
add_test(NAME integration.campaign_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_resume.sh $<TARGET_FILE:roverpil-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_resume
                 ${PROJECT_SOURCE_DIR}/flight/learned/model/unet3.rplh)
set_tests_properties(integration.campaign_resume PROPERTIES TIMEOUT 300)
# Issue 11: a single-node Slurm cluster on localhost runs a campaign as a job array, cancelled and
# resubmitted; skipped (77) only when not root.
add_test(NAME integration.campaign_slurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_slurm.sh $<TARGET_FILE:roverpil-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_slurm)
set_tests_properties(integration.campaign_slurm PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77)
# Issue 11: roverpil report (matplotlib) on the shipped small campaign.
add_test(NAME integration.report
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_cli.sh $<TARGET_FILE:roverpil-cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/campaign_small
                 ${CMAKE_CURRENT_BINARY_DIR}/report)
set_tests_properties(integration.report PROPERTIES TIMEOUT 120)
# Issue 11: the measurements behind docs/experiments.md's differences from the paper, on a
# hand-made campaign folder.
add_test(NAME integration.paper_differences
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper_differences.sh
                 ${PROJECT_SOURCE_DIR}/tools/report/paper_differences.py
                 ${CMAKE_CURRENT_BINARY_DIR}/paper_differences)
set_tests_properties(integration.paper_differences PROPERTIES TIMEOUT 60)

# The learned heuristic: the dataset generator on one short run, and a one-epoch training on the
# repository's fixture round-tripped through the flight (docs/learned.md).
add_test(NAME integration.dataset_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dataset_cli.sh $<TARGET_FILE:roverpil-cli>
                 ${PROJECT_SOURCE_DIR}/tools/learn ${CMAKE_CURRENT_BINARY_DIR}/dataset_cli)
set_tests_properties(integration.dataset_cli PROPERTIES TIMEOUT 600)
add_test(NAME integration.learned_smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/learned_smoke.sh $<TARGET_FILE:roverpil-cli>
                 $<TARGET_FILE:flight-cycle> $<TARGET_FILE:learned_golden>
                 ${PROJECT_SOURCE_DIR}/tests/fixtures/learned ${CMAKE_CURRENT_BINARY_DIR}/learned_smoke)
set_tests_properties(integration.learned_smoke PROPERTIES TIMEOUT 300)

# Timing budgets with the native flight's ACE-count clock: a tight budget fails naming phase,
# value, limit and cycle; roverpil budget re-checks stored runs; JUnit time and properties.
add_test(NAME integration.budget_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/budget_cli.sh $<TARGET_FILE:roverpil-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/budget_cli)
set_tests_properties(integration.budget_cli PROPERTIES TIMEOUT 300)
# Under the emulator: per-phase counters, --clock-hz, and a coarse --sweep on a 3 m drive.
add_test(NAME integration.budget_emulated
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/budget_emulated.sh $<TARGET_FILE:roverpil-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/budget_emulated)
set_tests_properties(integration.budget_emulated PROPERTIES TIMEOUT 600)

add_test(NAME regression.suite
         COMMAND $<TARGET_FILE:roverpil-cli> suite ${PROJECT_SOURCE_DIR}/scenarios/suites/regression.yaml
                 --jobs 2 --out ${CMAKE_CURRENT_BINARY_DIR}/regression
                 --junit ${CMAKE_CURRENT_BINARY_DIR}/regression_junit.xml)
set_tests_properties(regression.suite PROPERTIES TIMEOUT 600)

# The processor-in-the-loop run under the RAD750 emulator: goal, determinism, same decisions as native.
add_test(NAME integration.run_emulated
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_emulated.sh $<TARGET_FILE:roverpil-cli>
                 ${PROJECT_SOURCE_DIR}/scenarios/demo.yaml ${CMAKE_CURRENT_BINARY_DIR}/run_emulated
                 $<TARGET_FILE:flight_nav_harness> $<TARGET_FILE:flight-nav>)
set_tests_properties(integration.run_emulated PROPERTIES TIMEOUT 900)

# A corrupted frame is rejected by the flight with its reason (exit 2), not planned on.
add_test(NAME integration.flight_nav_rejects_corrupted_frame
         COMMAND ${CMAKE_COMMAND} -E env RP_CORRUPT_CYCLE=2
                 $<TARGET_FILE:flight_nav_harness> flat 3 ${CMAKE_CURRENT_BINARY_DIR} -- $<TARGET_FILE:flight-nav>)
set_tests_properties(integration.flight_nav_rejects_corrupted_frame PROPERTIES
  WILL_FAIL OFF
  PASS_REGULAR_EXPRESSION "flight-nav: SensorFrame: CRC mismatch \\(corrupted frame\\).*the flight rejected cycle 2's frame")

# Issue 13: the link's process hygiene on live runs (loopback-bound sockets, no inherited
# descriptors, the flight dies with its ground in both modes, a PIL flight without a ground is
# exit 3), and every malformed input of the issue with its exit code and message.
add_test(NAME integration.link_hygiene
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/link_hygiene.sh $<TARGET_FILE:roverpil-cli>
                 ${PROJECT_SOURCE_DIR}/scenarios/demo.yaml ${CMAKE_CURRENT_BINARY_DIR}/link_hygiene)
set_tests_properties(integration.link_hygiene PROPERTIES TIMEOUT 300)
add_test(NAME integration.bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:roverpil-cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
set_tests_properties(integration.bad_input PROPERTIES TIMEOUT 300)
