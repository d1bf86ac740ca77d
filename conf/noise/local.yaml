# Noise on the mapping (curriculum.noise; docs/design.md, "Noise on the mapping").
kind: local
n: 40                 # increments: many, so sharp local bumps
sigma: 1.0            # their spread (a normal truncated to [0, 1], mean 0.5)
