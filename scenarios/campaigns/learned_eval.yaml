# The learned heuristic's open-loop evaluation (docs/validation.md, "Learned heuristic"): baseline
# closed-loop runs on complex terrains, frames recorded, each then replayed through the flight
# with every heuristic (roverpil replay), so that the heuristics are compared on the same cycles:
#   roverpil campaign scenarios/campaigns/learned_eval.yaml --record-frames --out DIR
#   for each DIR/runs/RUN: roverpil replay DIR/runs/RUN --heuristic H --out TABLE/RUN_H.csv
#   tools/report/learned_replay_table.py TABLE
# Complex terrains as the dataset draws them, 20 m goals; the seed is apart from the dataset's
# (1010) and from every experiment campaign's (1, 2, 9), so none of these terrains is trained on.
version: 1
name: learned_eval
flight: native
trials: 10
goal_m: 20
time_limit_s: 3600
seed: 1020
terrain_classes:
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
variants:
  baseline: {heuristic: none}
