# The roverpil CLI. Every tools/cmd_*.cpp registers one subcommand (see command.hpp).
add_library(rp_tools_support STATIC plan_run.cpp figures.cpp scenario_run.cpp self_path.cpp
  cli.cpp run_report.cpp out_lock.cpp
  domain_lease.cpp run_pool.cpp campaign_trials.cpp dataset.cpp
  campaign/trial_store.cpp campaign/results.cpp campaign/progress.cpp campaign/slurm.cpp
  budget/report.cpp budget/sweep.cpp)
target_include_directories(rp_tools_support PUBLIC ${PROJECT_SOURCE_DIR})
# The figure scripts (matplotlib, /usr/bin/python3) the report commands run; ROVERPIL_REPORT_DIR
# overrides.
target_compile_definitions(rp_tools_support PRIVATE
  ROVERPIL_MODEL_FILE="${PROJECT_SOURCE_DIR}/flight/learned/model/unet3.rplh"
  RP_REPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/report")
target_link_libraries(rp_tools_support PUBLIC rp_flight_app rp_ground rp_link rp_emulator opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)

file(GLOB RP_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(roverpil-cli main.cpp ${RP_COMMAND_SOURCES})
target_include_directories(roverpil-cli PRIVATE ${PROJECT_SOURCE_DIR})
foreach(lib rp_tools_support rp_flight rp_flight_app rp_ground rp_link rp_emulator)
  if(TARGET ${lib})
    target_link_libraries(roverpil-cli PRIVATE ${lib})
  endif()
endforeach()
target_link_libraries(roverpil-cli PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(roverpil-cli PRIVATE ROVERPIL_LEARN_DIR="${PROJECT_SOURCE_DIR}/tools/learn")

# roverpil-emu: the `emu` command alone, linked with the emulator and the DDS link only, so that
# starting it loads a handful of shared libraries instead of the CLI's ~150 (OpenCV, SUNDIALS
# with MPI, ...): the ground starts one per emulated run (docs/emulator.md, "Start-up").
add_executable(roverpil-emu main.cpp cmd_emu.cpp cli.cpp self_path.cpp
               ${PROJECT_SOURCE_DIR}/ground/ops/plain.cpp)
target_include_directories(roverpil-emu PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(roverpil-emu PRIVATE rp_emulator)
target_link_options(roverpil-emu PRIVATE -Wl,--as-needed)

# roverpil-flight: the `flight` command alone (the native flight over DDS), for the same reason:
# the ground starts one per native run, and the CLI's start-up (loading and initialising its
# ~150 libraries: 0.13 s of CPU in a trial's profile, 0.2 s for `flight --help`) was 4 % of the
# flight process's time (docs/performance.md, "A faster ground, fourth step").
add_executable(roverpil-flight main.cpp cmd_flight.cpp cli.cpp self_path.cpp
               ${PROJECT_SOURCE_DIR}/ground/ops/plain.cpp)
target_include_directories(roverpil-flight PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(roverpil-flight PRIVATE rp_flight_app rp_link)
target_link_options(roverpil-flight PRIVATE -Wl,--as-needed)

# roverpil report runs this script from the build tree (build_dir()/tools/report/report.py).
configure_file(report/report.py ${CMAKE_CURRENT_BINARY_DIR}/report/report.py COPYONLY)
