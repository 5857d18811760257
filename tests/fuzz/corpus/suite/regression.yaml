# The regression suite CI runs (native flight): stored expectations live in each scenario.
version: 1
name: regression
flight: native
scenarios:
  - ../demo.yaml
  - ../benign.yaml
  - ../complex.yaml
  - ../operator_sequence.yaml
  - ../keep_out_detour.yaml
