# Noise on the mapping (curriculum.noise; docs/design.md, "Noise on the mapping").
kind: global
n: 4                  # increments: few, so a smooth curve far from the diagonal
sigma: 1.0            # their spread (a normal truncated to [0, 1], mean 0.5)
