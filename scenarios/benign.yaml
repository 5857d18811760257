# Benign AutoNav (paper: CFA <= 7 % and slope <= 15 deg): 30 m on CFA 5 %, 8 deg cross-slope.
version: 1
name: benign
seed: 11
terrain: "random:cfa=0.05,slope=8,aspect=90,seed=11,clear=3"
planner: {heuristic: none, tree: baseline, min_evaluations: 250}
time_limit_s: 7200
sequence:
  - autonav_to: {x: 30, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
