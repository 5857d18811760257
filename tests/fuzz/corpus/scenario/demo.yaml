# The demo: about 20 m of AutoNav on moderate terrain (CFA 8 %, 5 deg slope), the flight on the
# emulated RAD750 (the regression suite runs it natively).
version: 1
name: demo
seed: 10
flight: emulated
terrain: "random:cfa=0.08,slope=5,seed=10,clear=3"
start: {x: 0, y: 0, heading_deg: 0}
planner: {heuristic: none, tree: baseline, min_evaluations: 250}
timing: {drive_speed_mps: 0.042, stereo_latency_s: 10, ace_seconds: 0.015, overhead_seconds: 0.5}
time_limit_s: 7200
sequence:
  - autonav_to: {x: 20, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
