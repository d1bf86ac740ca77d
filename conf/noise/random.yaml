# Noise on the mapping (curriculum.noise; docs/design.md, "Noise on the mapping").
kind: random
n: 8                  # knots equally spaced in x, y uniform in [0, 1]
