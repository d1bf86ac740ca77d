# The target task alone: c = 1 always.
name: none
label: target
