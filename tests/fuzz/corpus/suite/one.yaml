version: 1
name: s
flight: native
scenarios:
  - ok.yaml
