# Keep-out detour: an operator keep-out zone (a 4 m x 8 m hazard the cameras cannot judge, e.g.
# loose sand) lies across the straight line to the goal. AutoNav must route around it; the ground
# ends the run as safety_violation if the rover's body origin ever enters the zone.
version: 1
name: keep_out_detour
seed: 12
terrain: "random:cfa=0.03,slope=3,seed=12,clear=3"
planner: {heuristic: none, tree: baseline, min_evaluations: 250}
time_limit_s: 7200
sequence:
  - keep_out: [[8, -4], [12, -4], [12, 4], [8, 4]]
  - autonav_to: {x: 20, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
