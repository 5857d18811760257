# A short processor-in-the-loop run for the path-independence test (tests/differential,
# path_independence.sh): a few planning cycles of the emulated flight, 3 m of AutoNav.
version: 1
name: short_emulated
seed: 4
flight: emulated
terrain: "random:cfa=0.08,slope=5,seed=10,clear=3"
start: {x: 0, y: 0, heading_deg: 0}
planner: {heuristic: none, tree: baseline, min_evaluations: 250}
timing: {drive_speed_mps: 0.042, stereo_latency_s: 10, ace_seconds: 0.015, overhead_seconds: 0.5}
time_limit_s: 3600
sequence:
  - autonav_to: {x: 3, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
