# Training preset `demo` (`--preset demo`): ~20-25 s on 2 cores (full 10-material dense data, PINN).
extends: training
preset: demo
architecture:
  state: {hidden: [128, 128, 64, 32]}
schedule:
  stage1: {epochs: 200, lr: 1.0e-3, patience: 80}
  stage2: {epochs: 200, lr: 5.0e-4}
  stage3: {max_iter: 150}
  ude_g: {epochs: 300, lr: 2.0e-2}
