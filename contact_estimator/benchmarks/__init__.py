"""Benchmark areas: each module exposes run(quick: bool = False) -> dict (see contact_estimator.bench)."""
