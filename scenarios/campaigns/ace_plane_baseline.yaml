# Issue 9's closed-loop check of ACE in the terrain's plane: the baseline ranking, native flight
# (ACE-count clock), 40 terrains per class drawn as the paper draws them, 80 m goals
# (docs/validation.md, "ACE in the terrain's plane: closed loop").
version: 1
name: ace_plane_baseline
flight: native
trials: 40
goal_m: 80
time_limit_s: 7200
seed: 9
terrain_classes:
  benign: {class: benign, cfa: [0.0, 0.07], slope_deg: [0, 15]}
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
variants:
  baseline: {heuristic: none}
