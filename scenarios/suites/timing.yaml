# Planning-time budgets under the emulated RAD750 (slow: each scenario emulates every cycle).
version: 1
name: timing
flight: emulated
scenarios:
  - ../timing/demo_budget.yaml
  - ../timing/benign_133mhz.yaml
