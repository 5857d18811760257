# An operator's blind drive (roverpil drive --sequence; format in docs/ground-sim.md).
# Units: turn in degrees (counter-clockwise positive), curvature in 1/m (positive bends left),
# lengths in metres (negative reverses). Executed at the published speeds (FACTS §1).
- straight: 3.0
- turn: 30
- arc: {curvature: 0.1, length: 4.0}
- arc: {curvature: -0.15, length: 3.0}
- turn: -45
- straight: 2.0
