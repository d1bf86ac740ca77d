# No noise on the mapping.
kind: none
