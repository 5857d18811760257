# The paper's three experiments side by side on the same terrains (native flight, ACE-count clock):
#   baseline        ENav's ranking, stop rule M = 250                         (all experiments)
#   gradient        + gradient-convolution heuristic                          (Experiment 1)
#   gradient_no_min + no minimum number of ACE evaluations (first feasible)   (Experiment 2)
#   broad_no_min    + the broad tree (4050 paths)                             (Experiment 3)
# The learned heuristic is not implemented. 10 terrains per class, 30 m goals.
version: 1
name: experiments
flight: native
trials: 10
goal_m: 30
time_limit_s: 3600
seed: 2
terrain_classes:
  benign: {cfa: [0.02, 0.07], slope_deg: [0, 15]}
  complex: {cfa: [0.08, 0.15], slope_deg: [5, 20]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
  gradient_no_min: {heuristic: gradient, min_evaluations: 0, first_feasible: true}
  broad_no_min: {heuristic: gradient, tree: broad, min_evaluations: 0, first_feasible: true}
