# Experiment 1 with the flight on the emulated RAD750 (rad750-200): baseline against the
# gradient-convolution and the learned heuristic (whose inference then costs emulated time), 40
# terrains per class of the paper's classes, 80 m goals.
# Overthink is then measured in emulated time (the rover stopped waiting for the plan) beside the
# paper's ACE-count proxy (> 275 evaluations). An emulated 80 m trial takes several times a native
# one's host time: run it with --slurm, or locally in the background (it resumes).
version: 1
name: experiment1_emulated
flight: emulated
trials: 40
goal_m: 80
time_limit_s: 7200
seed: 12
terrain_classes:
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
  benign: {class: benign, cfa: [0.0, 0.07], slope_deg: [0, 15]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
  learned: {heuristic: learned}
