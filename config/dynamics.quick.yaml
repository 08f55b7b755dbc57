# Dynamics training preset `quick` (`--preset quick`): a smoke run (tests, make demo).
extends: dynamics
preset: quick
shooting: {stride: 12}
optimiser: {iters: 80, lr: 2.0e-2}
log_every: 20
