"""The study: the paper's factorial grid of trained models, its results, report and figures."""
from contact_estimator.study.cells import (
                                           cell_id,
                                           expand_cells,
                                           hash_basis,
                                           load_study_config,
                                           resolve_training_config,
                                           study_hash,
)
from contact_estimator.study.cli import main
from contact_estimator.study.results import Results, load_results
from contact_estimator.study.runner import run_study

__all__ = ['Results', 'cell_id', 'expand_cells', 'hash_basis', 'load_results', 'load_study_config',
           'main', 'resolve_training_config', 'run_study', 'study_hash']
