"""The torch device of a `device` argument: the one place that checks it (trainer `--device`,
study `--device`, the estimator's `device` parameter for backend torch)."""
import os

import torch


def resolve_device(device) -> torch.device:
    """torch.device of a `device` argument ('cpu', 'cuda', 'cuda:N' or a torch.device); a clear
    ValueError for anything else, and for CUDA when this torch has no usable GPU."""
    try:
        dev = torch.device(device if device is not None else 'cpu')
    except (RuntimeError, TypeError) as exc:
        raise ValueError(f"device must be 'cpu' or 'cuda[:N]', got {device!r}") from exc
    if dev.type not in ('cpu', 'cuda'):
        raise ValueError(f"device must be 'cpu' or 'cuda[:N]', got {device!r}")
    if dev.type == 'cuda':
        if not torch.cuda.is_available():
            raise ValueError(f'device {device!r} requested but torch.cuda.is_available() is False '
                             f'(torch {torch.__version__}); use --device cpu')
        if dev.index is not None and dev.index >= torch.cuda.device_count():
            raise ValueError(f'device {device!r}: only {torch.cuda.device_count()} CUDA device(s)')
        # deterministic cuBLAS (torch.use_deterministic_algorithms); must be set before cuBLAS starts
        os.environ.setdefault('CUBLAS_WORKSPACE_CONFIG', ':4096:8')
    return dev
