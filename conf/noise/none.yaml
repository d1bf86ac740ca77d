# Noise on the mapping (curriculum.noise); parameters at their documented defaults.
kind: none
