# An operator-style plan: blind arcs and a turn to leave the start area, then AutoNav to a waypoint.
version: 1
name: operator_sequence
seed: 5
terrain: "random:cfa=0.06,slope=4,seed=5,clear=6"
time_limit_s: 7200
sequence:
  - straight: 2.0
  - arc: {curvature: 0.1, length: 3.0}
  - turn: -17
  - autonav_to: {x: 15, y: 8, tolerance: 1.0}
expect:
  outcome: reached_goal
