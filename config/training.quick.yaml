# Training preset `quick` (`--preset quick`): tests / CI, seconds per model.
extends: training
preset: quick
architecture:
  state: {hidden: [64, 64, 32]}
schedule:
  stage1: {epochs: 200, lr: 3.0e-3, patience: 60, batch_size: null}
  stage2: {epochs: 200, lr: 1.0e-3, batch_size: null}
  stage3: {max_iter: 200}
  ude_g: {epochs: 200, lr: 2.0e-2}
