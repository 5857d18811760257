# Complex AutoNav (CFA 12 %, 12 deg): 30 m with the gradient-convolution heuristic.
version: 1
name: complex
seed: 23
terrain: "random:cfa=0.12,slope=12,seed=23,clear=3"
planner: {heuristic: gradient, tree: baseline, min_evaluations: 250}
time_limit_s: 7200
sequence:
  - autonav_to: {x: 30, y: 0, tolerance: 1.0}
expect:
  # With ACE in the terrain's plane the rover reaches the goal (57 cycles, 597 ACE evaluations
  # a cycle on average); before it, the world-vertical ACE found no feasible path within 10 m
  # (docs/validation.md).
  outcome: reached_goal
