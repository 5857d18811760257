# Timing budget check: the demo traverse with the flight on the emulated RAD750 (rad750-200).
# The budget of a 1 m step is 23.8 s of driving minus 10 s of stereo latency = 13.8 s; the
# planning-time p95 must stay inside it and the rover must not stop for more than 10 % of cycles.
version: 1
name: demo_budget
seed: 10
flight: emulated
emulator_profile: rad750-200
terrain: "random:cfa=0.08,slope=5,seed=10,clear=3"
time_limit_s: 7200
sequence:
  - autonav_to: {x: 20, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
  max_planning_p95_s: 13.8
  max_overthink_rate: 0.10
