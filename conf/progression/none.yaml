# The target task alone: c = 1 always.
name: none
label: target
title: Target only              # display only: the row's name in tables and figures
