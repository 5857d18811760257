# The learned heuristic's training set (docs/learned.md, "Dataset"): `roverpil dataset` runs the
# baseline ranking, native flight (ACE-count clock), on 750 terrains per class drawn as the paper
# draws them, and samples 8 heightmaps per run (paper: 1500 terrains x 8 = 12000 pairs).
# 20 m goals instead of the paper's 80 m: a run's heightmaps come from its first cycles as well as
# from its last, and 20 m runs take a quarter of the host time; the seed is apart from every
# evaluation campaign's (1, 2, 9), so no evaluation terrain is trained on.
version: 1
name: learned_dataset
flight: native
trials: 750
goal_m: 20
time_limit_s: 3600
seed: 1010
terrain_classes:
  benign: {class: benign, cfa: [0.0, 0.07], slope_deg: [0, 15]}
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
variants:
  baseline: {heuristic: none}
