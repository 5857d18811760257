# The benign traverse on a 133 MHz RAD750 (FACTS §6: clock a parameter), held to the same budgets
# as demo_budget: a requirement does not relax with a slower processor.
version: 1
name: benign_133mhz
seed: 11
flight: emulated
emulator_profile: rad750-133
terrain: "random:cfa=0.05,slope=8,aspect=90,seed=11,clear=3"
time_limit_s: 7200
# Host seconds the ground waits for a command: an emulated cycle of 1 G cycles takes minutes of
# host time on a loaded 2-core machine (the 120 s default cut a suite run short here).
timing: {watchdog_s: 900}
sequence:
  - autonav_to: {x: 30, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
  budgets:
    map: {p95_s: 0.5, max_s: 13.8}
    terrain_analysis: {p95_s: 1.0, max_s: 13.8}
    ranking: {p95_s: 0.5, max_s: 13.8}
    ace: {p50_s: 4.125, p95_s: 11.8, max_s: 13.8}
    planning: {p95_s: 13.8, max_s: 13.8}
    overthink_rate_time: 0.10
    stopped_time_s: 60
