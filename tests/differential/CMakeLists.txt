# Differential corpus (emulator vs qemu-ppc), timing micro-benchmarks and CLI checks for
# `roverpil emu`. Guest programs are built here with the cross compiler (host build only).
find_program(RP_PPC_GCC powerpc-linux-gnu-gcc)
find_program(RP_PPC_GXX powerpc-linux-gnu-g++)
if(NOT RP_PPC_GCC OR NOT RP_PPC_GXX OR NOT TARGET roverpil-cli OR NOT TARGET rp_emulator)
  message(STATUS "tests/differential: cross compiler or roverpil-cli missing; tests not registered")
  return()
endif()

set(RP_GUEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/guest)
set(RP_GUEST_FLAGS -mcpu=750 -mhard-float -static -O2)
set(RP_CLI $<TARGET_FILE:roverpil-cli>)
set(RP_HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(RP_GUESTS "")

# rp_guest(NAME SOURCE): SOURCE cross-compiled to ${RP_GUEST_DIR}/NAME.
function(rp_guest name source)
  if(source MATCHES "\\.cpp$")
    set(compiler ${RP_PPC_GXX})
    set(extra -std=c++17 -isystem ${EIGEN3_INCLUDE_DIR})
  else()
    set(compiler ${RP_PPC_GCC})
    set(extra -std=gnu11)
  endif()
  add_custom_command(
    OUTPUT ${RP_GUEST_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RP_GUEST_DIR}
    COMMAND ${compiler} ${RP_GUEST_FLAGS} ${extra} -o ${RP_GUEST_DIR}/${name} ${source} -lm
    DEPENDS ${source}
    COMMENT "PowerPC 750 guest ${name}"
    VERBATIM)
  set(RP_GUESTS ${RP_GUESTS} ${RP_GUEST_DIR}/${name} PARENT_SCOPE)
endfunction()

if(NOT EIGEN3_INCLUDE_DIR)
  set(EIGEN3_INCLUDE_DIR /usr/include/eigen3)
endif()

# ---- the corpus: compared with qemu-ppc -cpu 750 ---------------------------------------------
set(RP_QEMU_CORPUS int_edge cr_xer fp_arith printf_doubles strings malloc_heavy setjmp_longjmp
    asm_misc self_modifying segfault random_ops bench_integer bench_fp
    sys_files sys_fds sys_process  # the file, descriptor and process calls of issue 12
    mul_mixed)  # multiplies, dcbz and live-in entries in block schedules (issue 12)
set(RP_QEMU_CORPUS_CXX cpp_exceptions cpp_virtual stl_containers eigen_small)
foreach(name ${RP_QEMU_CORPUS})
  rp_guest(${name} ${RP_HERE}/programs/${name}.c)
endforeach()
foreach(name ${RP_QEMU_CORPUS_CXX})
  rp_guest(${name} ${RP_HERE}/programs/${name}.cpp)
endforeach()
rp_guest(trig ${RP_HERE}/programs/trig.c)
rp_guest(clock_enosys ${RP_HERE}/programs/clock_enosys.c)  # emulated time: not comparable with qemu
rp_guest(auxv_clock ${RP_HERE}/programs/auxv_clock.c)      # the 750 kernel's auxv, emulated time
rp_guest(stdin_echo ${RP_HERE}/programs/stdin_echo.c)
rp_guest(unimplemented ${RP_HERE}/programs/unimplemented.c)
rp_guest(illegal ${RP_HERE}/programs/illegal.c)
rp_guest(hot_function ${RP_HERE}/programs/hot_function.c)  # --profile-functions
rp_guest(micro ${RP_HERE}/micro/micro.c)
add_custom_target(differential_guests ALL DEPENDS ${RP_GUESTS})

foreach(name ${RP_QEMU_CORPUS} ${RP_QEMU_CORPUS_CXX})
  add_test(NAME differential.qemu.${name}
           COMMAND ${RP_HERE}/compare.sh ${RP_CLI} qemu ${QEMU_PPC} ${RP_GUEST_DIR}/${name})
endforeach()
# Without the model the run loop threads whole blocks (isa/semantics.cpp) and reports faults
# from the threaded forms: part of the corpus again with --timing off.
foreach(name int_edge cr_xer fp_arith segfault self_modifying random_ops malloc_heavy
        cpp_exceptions stl_containers)
  add_test(NAME differential.qemu_untimed.${name}
           COMMAND ${RP_HERE}/compare.sh ${RP_CLI} qemu ${QEMU_PPC} ${RP_GUEST_DIR}/${name})
  set_tests_properties(differential.qemu_untimed.${name} PROPERTIES ENVIRONMENT "RP_EMU_FLAGS=--timing off")
endforeach()

# glibc's sin/cos/asin/atan2 execute mffscrn, on which qemu-ppc 7.2 raises SIGILL (FACTS.md
# section 7): this program is compared with the same source built for the host instead, which
# is valid because glibc's double-precision trigonometry rounds identically on both.
add_executable(rp_differential_trig_host programs/trig.c)
target_compile_options(rp_differential_trig_host PRIVATE -ffp-contract=off)
target_link_libraries(rp_differential_trig_host PRIVATE m)
add_test(NAME differential.host.trig
         COMMAND ${RP_HERE}/compare.sh ${RP_CLI} host $<TARGET_FILE:rp_differential_trig_host>
                 ${RP_GUEST_DIR}/trig)

# ---- bad input and infrastructure failures ----------------------------------------------------
add_test(NAME emu.rejects_wrong_machine
         COMMAND ${RP_HERE}/expect_failure.sh 2 "ELF machine 62 (x86-64), not PowerPC"
                 ${RP_CLI} emu $<TARGET_FILE:rp_differential_trig_host>)
add_test(NAME emu.rejects_missing_program
         COMMAND ${RP_HERE}/expect_failure.sh 2 "cannot open" ${RP_CLI} emu /nonexistent/program)
add_test(NAME emu.rejects_unknown_profile
         COMMAND ${RP_HERE}/expect_failure.sh 2 "timing profile 'nosuch'"
                 ${RP_CLI} emu --profile nosuch ${RP_GUEST_DIR}/int_edge)
add_test(NAME emu.segfault_is_reported
         COMMAND ${RP_HERE}/expect_failure.sh 139
                 "segmentation fault: guest address 0x00000000|in store_through"
                 ${RP_CLI} emu ${RP_GUEST_DIR}/segfault)
add_test(NAME emu.unimplemented_instruction_stops
         COMMAND ${RP_HERE}/expect_failure.sh 3
                 "unimplemented instruction at 0x|word 0x7c60226c|in read_external"
                 ${RP_CLI} emu ${RP_GUEST_DIR}/unimplemented)
# A word the 750 rejects is the guest's SIGILL (132), as under qemu-ppc, with the word named.
foreach(mode zero fsqrt mfmsr)
  add_test(NAME differential.qemu.illegal_${mode}
           COMMAND ${RP_HERE}/compare.sh ${RP_CLI} qemu ${QEMU_PPC} ${RP_GUEST_DIR}/illegal ${mode})
endforeach()
add_test(NAME emu.illegal_instruction_is_sigill
         COMMAND ${RP_HERE}/expect_failure.sh 132
                 "illegal instruction at 0x|word 0xfc20102c|fsqrt f1, f2|in execute|(SIGILL)"
                 ${RP_CLI} emu ${RP_GUEST_DIR}/illegal fsqrt)
add_test(NAME emu.limits_and_signals
         COMMAND ${RP_HERE}/limits_signals.sh ${RP_CLI} ${RP_GUEST_DIR}/random_ops)
add_test(NAME emu.rejects_bad_limits
         COMMAND ${RP_HERE}/expect_failure.sh 2 "--max-instructions: '12x' is not a whole number in [1, 9007199254740992]"
                 ${RP_CLI} emu --max-instructions 12x ${RP_GUEST_DIR}/int_edge)

# ---- what the process sees: auxv, PVR, time base, clocks ------------------------------------
add_test(NAME emu.auxv_pvr_timebase_clocks
         COMMAND ${RP_HERE}/expect_output.sh ${RP_CLI} ${RP_HERE}/programs/auxv_clock.expected
                 ${RP_GUEST_DIR}/auxv_clock)

add_test(NAME emu.stdio_and_exit_status_pass_through
         COMMAND ${RP_HERE}/stdio_passthrough.sh ${RP_CLI} ${RP_GUEST_DIR}/stdin_echo)

# ---- stats, trace, determinism ---------------------------------------------------------------
add_test(NAME emu.stats_and_trace COMMAND ${RP_HERE}/stats_keys.sh ${RP_CLI} ${RP_GUEST_DIR}/int_edge)
add_test(NAME emu.counts_unimplemented_syscalls
         COMMAND ${RP_HERE}/enosys.sh ${RP_CLI} ${RP_GUEST_DIR}/clock_enosys)
add_test(NAME emu.deterministic_cycles
         COMMAND ${RP_HERE}/same_cycles.sh ${RP_CLI} ${RP_GUEST_DIR}/clock_enosys)
add_test(NAME emu.deterministic_cycles_stl
         COMMAND ${RP_HERE}/same_cycles.sh ${RP_CLI} ${RP_GUEST_DIR}/stl_containers)
# Without the model blocks chain in the threaded code: the same instructions retire as with it.
add_test(NAME emu.untimed_instruction_counts
         COMMAND ${RP_HERE}/untimed_counts.sh ${RP_CLI} ${RP_GUEST_DIR}/segfault
                 ${RP_GUEST_DIR}/self_modifying ${RP_GUEST_DIR}/setjmp_longjmp
                 ${RP_GUEST_DIR}/cpp_exceptions ${RP_GUEST_DIR}/illegal ${RP_GUEST_DIR}/int_edge)
add_test(NAME emu.profile_functions
         COMMAND ${RP_HERE}/function_profile.sh ${RP_CLI} ${RP_GUEST_DIR}/hot_function)
# A shared CPU: caches emptied every 20 000 cycles (docs/timing-model.md, profiles).
add_test(NAME timing.cache_flush_interval
         COMMAND ${RP_HERE}/cache_flush.sh ${RP_CLI} ${RP_GUEST_DIR}/bench_integer
                 ${RP_HERE}/profiles/flush-20k.json 20000)

# ---- timing micro-benchmarks (docs/timing-model.md, "Validation") ------------------------------
# MODE EXPECTED TOLERANCE: plain chains must be exact (0.01 cycle/iteration is the measurement
# resolution after start-up cancels); cache and branch cases carry a documented tolerance.
set(RP_MICRO
  "add 8 0.01"            # 8 dependent add, 1 cycle each (FACTS 6)
  "add_pairs 8 0.01"      # 16 adds as 2 independent chains: 2 per cycle (dual issue)
  "mullw_small 8 0.01"    # 4 dependent mullw, 8-bit multiplier: 2 cycles each
  "mullw_16 12 0.01"      # 16-bit multiplier: 3 cycles each
  "mullw_large 20 0.01"   # 32-bit multiplier: 5 cycles each
  "divw 38 0.01"          # 2 dependent divw, 19 each
  "lwz_hit 8 0.01"        # 4 dependent lwz hitting L1, 2 cycles load-use each
  "fadds 12 0.01"         # 4 dependent fadds, 3 each
  "fmul 16 0.01"          # 4 dependent fmul (double), 4 each
  "fmadd 16 0.01"         # 4 dependent fmadd (double), 4 each
  "fdivs 34 0.01"         # 2 dependent fdivs, 17 each
  "fdiv 62 0.01"          # 2 dependent fdiv, 31 each
  "lwz_miss 32 0.5"       # every load misses: 2 + 24 memory (12 bus x 2) + 6 reload
  "branch_never 5 0.25"   # LFSR (4-deep chain) + compare + predicted-not-taken beq
  "branch_always 5 0.25"  # the same, beq predicted taken after warm-up; BTIC hit
  "branch_random 6.75 0.5")  # beq on an LFSR bit: ~50% mispredicted, 2-cycle refetch after resolve
foreach(entry ${RP_MICRO})
  separate_arguments(parts UNIX_COMMAND "${entry}")
  list(GET parts 0 mode)
  list(GET parts 1 expected)
  list(GET parts 2 tolerance)
  add_test(NAME timing.micro.${mode}
           COMMAND ${RP_HERE}/micro.sh ${RP_CLI} ${RP_GUEST_DIR}/micro ${mode} ${expected} ${tolerance})
endforeach()
# With the 1 MB L2 profile the forced-miss chain hits L2: 2 + 8 (L2) + 6 (reload).
add_test(NAME timing.micro.lwz_miss_l2
         COMMAND ${RP_HERE}/micro.sh ${RP_CLI} ${RP_GUEST_DIR}/micro lwz_miss 16 0.5 ppc750-l2-1m)

# ---- unit tests of the tables (decode, timing), caches, profiles --------------------------------
if(TARGET GTest::gtest_main)
  add_executable(rp_emulator_unit_tests unit/test_decode_table.cpp unit/test_timing_table.cpp)
  target_link_libraries(rp_emulator_unit_tests PRIVATE rp_emulator GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(rp_emulator_unit_tests TEST_PREFIX emulator.unit.)
endif()

# ---- the flight program under the emulator ---------------------------------------------------
# The PowerPC flight build (ExternalProject flight_ppc, ${ROVERPIL_PPC_DIR}); RP_PLAN_CLI and
# RP_HOST_FLIGHT_CYCLE may point at another build's tools when this tree lacks them.
if(ROVERPIL_PPC_DIR)
  set(RP_PPC_DIR ${ROVERPIL_PPC_DIR})
else()
  set(RP_PPC_DIR ${CMAKE_BINARY_DIR}/ppc)
endif()
if(NOT RP_PLAN_CLI)
  set(RP_PLAN_CLI ${RP_CLI})
endif()
if(NOT RP_HOST_FLIGHT_CYCLE AND TARGET flight-cycle)
  set(RP_HOST_FLIGHT_CYCLE $<TARGET_FILE:flight-cycle>)
endif()
# The top level adds the flight_ppc ExternalProject after tests/, so test for the host flight
# target (whose build always comes with the PowerPC one) rather than for flight_ppc.
if(TARGET flight-cycle OR EXISTS ${RP_PPC_DIR}/flight/app/flight-cycle)
  # The PowerPC flight unit tests pass under roverpil emu (functional run: --timing off keeps this
  # test about 4x shorter; the timed run is the same code path plus the model).
  add_test(NAME flight.emu.unit_tests
           COMMAND ${RP_CLI} emu --timing off ${RP_PPC_DIR}/tests/unit/flight/flight_unit_tests)
  if(RP_HOST_FLIGHT_CYCLE)
    add_test(NAME flight.emu.cycle_matches_host
             COMMAND ${RP_HERE}/flight_cycle.sh ${RP_CLI} ${RP_PLAN_CLI} ${RP_HOST_FLIGHT_CYCLE}
                     ${RP_PPC_DIR}/flight/app/flight-cycle ${QEMU_PPC})
  endif()
endif()

# ---- the cycle-count pin (docs/timing-model.md, "Pinned cycle counts") --------------------------
# Recorded before the emulator's speed work; every later change must keep these counts exactly.
add_test(NAME timing.pinned_cycle_counts
         COMMAND ${RP_HERE}/pin_cycles.sh check ${RP_CLI} ${RP_HERE}/cycle_pins.list
                 ${RP_HERE}/cycle_pins.txt ${RP_GUEST_DIR} ${RP_HERE}/pinned)
add_test(NAME emu.bench_help
         COMMAND ${RP_HERE}/expect_output_contains.sh "MIPS per CPU second|--baseline CLI"
                 ${RP_CLI} bench emulator --help)

# ---- results independent of where they are written (issue 12) -----------------------------------
if(TARGET flight-cycle OR EXISTS ${RP_PPC_DIR}/flight/app/flight-nav)
  add_test(NAME emu.results_independent_of_paths_and_load
           COMMAND ${RP_HERE}/path_independence.sh ${RP_CLI} ${RP_HERE}/scenarios/short_emulated.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/path_independence)
  set_tests_properties(emu.results_independent_of_paths_and_load PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
