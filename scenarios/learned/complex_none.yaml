# The learned heuristic's cost on the emulated RAD750 (docs/validation.md, "Learned heuristic"):
# the terrain of scenarios/complex.yaml, its 30 m leg, the flight on the emulator (rad750-200), ranking
# with heuristic none. The four files differ only in class and heuristic.
version: 1
name: complex_none
seed: 23
flight: emulated
emulator_profile: rad750-200
terrain: "random:cfa=0.12,slope=12,seed=23,clear=3"
planner: {heuristic: none, tree: baseline, min_evaluations: 250}
timing: {watchdog_s: 900}
time_limit_s: 3600
sequence:
  - autonav_to: {x: 30, y: 0, tolerance: 1.0}
