# The paper's Experiments 1-4 side by side on the same terrains, native flight (ACE-count clock),
# the paper's classes (FACTS §1: benign = CFA <= 7 % and slope <= 15 deg, complex otherwise, here
# up to CFA 20 % and 25 deg) and its 80 m goals:
#   baseline         ENav's ranking, stop rule M = 250                        (all experiments)
#   gradient         + gradient-convolution heuristic                         (Experiment 1)
#   learned          + the learned heuristic (the shipped model)              (Experiment 1)
#   gradient_no_min  gradient, no minimum number of ACE evaluations           (Experiment 2)
#   learned_no_min   learned, no minimum number of ACE evaluations            (Experiment 2)
#   broad_no_min     learned, no minimum, the broad tree, 18 x 15 x 15 paths  (Experiment 3)
#   deep_no_min      learned, no minimum, a third arc level after pruning     (Experiment 4)
# As in the paper, Experiments 3 and 4 run with the learned heuristic only. 200 terrains per class;
# complex is listed first so that a partial (interrupted, resumable) run holds complex trials
# first. `roverpil report` draws it.
version: 1
name: experiments
flight: native
trials: 200
goal_m: 80
time_limit_s: 7200
seed: 11
terrain_classes:
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
  benign: {class: benign, cfa: [0.0, 0.07], slope_deg: [0, 15]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
  learned: {heuristic: learned}
  gradient_no_min: {heuristic: gradient, min_evaluations: 0, first_feasible: true}
  learned_no_min: {heuristic: learned, min_evaluations: 0, first_feasible: true}
  broad_no_min: {heuristic: learned, tree: broad, min_evaluations: 0, first_feasible: true}
  deep_no_min: {heuristic: learned, tree: deep, min_evaluations: 0, first_feasible: true}
