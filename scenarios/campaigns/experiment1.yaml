# The paper's Experiment 1 in miniature: baseline ranking against the gradient-convolution
# heuristic on the same random terrains, benign (CFA <= 7 %, slope <= 15 deg) and complex
# (above either), native flight (ACE-count clock). The paper ran 780 complex trials to 80 m goals;
# this runs 20 per class to the same 80 m goals (docs/validation.md).
version: 1
name: experiment1
flight: native
trials: 20
goal_m: 80
time_limit_s: 7200
seed: 1
terrain_classes:
  # The paper's classes (FACTS §1): complex = CFA > 7 % or slope > 15 deg, up to CFA 20 % and
  # 25 deg; each trial weighted down the further it lies beyond the benign limits (cmd_campaign).
  benign: {class: benign, cfa: [0.0, 0.07], slope_deg: [0, 15]}
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
