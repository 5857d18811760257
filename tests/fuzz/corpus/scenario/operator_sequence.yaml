# An operator-style plan: blind arcs and a turn to leave the start area, a keep-out zone the
# operators drew around a hazard seen from orbit, the gradient heuristic switched on for the
# AutoNav leg, then AutoNav to a waypoint, and back to the ACE stop rule for a final short leg.
version: 1
name: operator_sequence
seed: 5
terrain: "random:cfa=0.06,slope=4,seed=5,clear=6"
time_limit_s: 7200
sequence:
  - straight: 2.0
  - arc: {curvature: 0.1, length: 3.0}
  - turn: -17
  - keep_out: [[9, 2], [12, 2], [12, 5], [9, 5]]
  - set: {planner: {heuristic: gradient}}
  - autonav_to: {x: 15, y: 8, tolerance: 1.0}
  - set: {planner: {heuristic: none, min_evaluations: 400}}
  - autonav_to: {x: 20, y: 8, tolerance: 1.0}
expect:
  outcome: reached_goal
