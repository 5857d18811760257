# The paper's three experiments side by side on the same terrains (native flight, ACE-count clock):
#   baseline        ENav's ranking, stop rule M = 250                         (all experiments)
#   gradient        + gradient-convolution heuristic                          (Experiment 1)
#   gradient_no_min + no minimum number of ACE evaluations (first feasible)   (Experiment 2)
#   broad_no_min    + the broad tree (4050 paths)                             (Experiment 3)
# The learned heuristic is not implemented. 10 terrains per class, 80 m goals (the paper's distance).
version: 1
name: experiments
flight: native
trials: 10
goal_m: 80
time_limit_s: 7200
seed: 2
terrain_classes:
  # The paper's classes (FACTS §1): complex = CFA > 7 % or slope > 15 deg, up to CFA 20 % and
  # 25 deg; each trial weighted down the further it lies beyond the benign limits (cmd_campaign).
  benign: {class: benign, cfa: [0.0, 0.07], slope_deg: [0, 15]}
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
  gradient_no_min: {heuristic: gradient, min_evaluations: 0, first_feasible: true}
  broad_no_min: {heuristic: gradient, tree: broad, min_evaluations: 0, first_feasible: true}
