# Ground truth with a Hunt-Crossley dissipative normal force 1.5 alpha k max(delta, 0) v that the
# LuGre model lacks (`--dataset-config dataset.hunt_crossley`).
extends: dataset
physics:
  unmodelled: {kind: hunt_crossley, alpha: 0.2}
