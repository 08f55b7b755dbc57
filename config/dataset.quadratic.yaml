# Ground truth with quadratic damping c2 v|v| that the LuGre model lacks (`--dataset-config
# dataset.quadratic`, `generate --config dataset.quadratic`): at the velocity of a quasi-static
# 100 N, 1 Hz push the quadratic force is half the linear damping force.
extends: dataset
physics:
  unmodelled: {kind: quadratic, beta: 0.5}
