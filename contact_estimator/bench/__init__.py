"""Benchmarks: one module per area (`run(quick=False) -> dict`), run by `bench.runner`."""
