# Timing budget check: the demo traverse with the flight on the emulated RAD750 (rad750-200).
# The budget of a 1 m step is 23.8 s of driving minus 10 s of stereo latency = 13.8 s. The phases'
# share of it is an allocation [A] (docs/validation.md, "Timing budgets"): map 0.5 s, terrain
# analysis 1.0 s, ranking 0.5 s as p95, ACE the remaining 11.8 s, each at most the whole step
# budget; ACE's p50 within 275 evaluations at 15 ms (FACTS §1: the paper's overthink threshold).
# The rover must not stop in more than 10 % of its cycles.
version: 1
name: demo_budget
seed: 10
flight: emulated
emulator_profile: rad750-200
terrain: "random:cfa=0.08,slope=5,seed=10,clear=3"
time_limit_s: 7200
# Host seconds the ground waits for a command: an emulated cycle of 1 G cycles takes minutes of
# host time on a loaded 2-core machine (the 120 s default cut a suite run short here).
timing: {watchdog_s: 900}
sequence:
  - autonav_to: {x: 20, y: 0, tolerance: 1.0}
expect:
  outcome: reached_goal
  budgets:
    map: {p95_s: 0.5, max_s: 13.8}
    terrain_analysis: {p95_s: 1.0, max_s: 13.8}
    ranking: {p95_s: 0.5, max_s: 13.8}
    ace: {p50_s: 4.125, p95_s: 11.8, max_s: 13.8}
    planning: {p95_s: 13.8, max_s: 13.8}
    overthink_rate_time: 0.10
    stopped_time_s: 60
