# The paper's Experiment 1 in miniature: baseline ranking against the gradient-convolution
# heuristic on the same random terrains, benign (CFA <= 7 %, slope <= 15 deg) and complex
# (above either), native flight (ACE-count clock). The paper ran 780 complex trials to 80 m goals;
# this runs 20 per class to 30 m goals so it finishes in minutes here (docs/validation.md).
version: 1
name: experiment1
flight: native
trials: 20
goal_m: 30
time_limit_s: 3600
seed: 1
terrain_classes:
  benign: {cfa: [0.02, 0.07], slope_deg: [0, 15]}
  complex: {cfa: [0.08, 0.15], slope_deg: [5, 20]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
