"""The study: the paper's factorial grid of trained models, its results, report and figures."""
from contact_estimator.study.cell_task import CellOutcome, CellPayload, run_cell
from contact_estimator.study.cells import (
                                           cell_id,
                                           expand_cells,
                                           hash_basis,
                                           load_study_config,
                                           resolve_training_config,
                                           study_hash,
)
from contact_estimator.study.cli import main
from contact_estimator.study.executor import RayExecutor
from contact_estimator.study.results import Results, load_results
from contact_estimator.study.runner import StudySummary, run_study

__all__ = ['CellOutcome', 'CellPayload', 'RayExecutor', 'Results',
           'StudySummary', 'cell_id', 'expand_cells', 'hash_basis', 'load_results',
           'load_study_config', 'main', 'resolve_training_config', 'run_cell', 'run_study',
           'study_hash']
