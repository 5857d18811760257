# The benign traverse on a 133 MHz RAD750 (FACTS §6: clock a parameter): same budget checks.
version: 1
name: benign_133mhz
seed: 11
flight: emulated
emulator_profile: rad750-133
terrain: "random:cfa=0.05,slope=8,aspect=90,seed=11,clear=3"
time_limit_s: 7200
sequence:
  - autonav_to: {x: 30, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
  max_planning_p95_s: 13.8
