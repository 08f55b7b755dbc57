"""Training: one three-stage schedule for every model kind (`train_model`), a shareable stage 1
(`train_stage1` -> `Stage1Result`), and the trainer CLI."""
from contact_estimator.training.config import (
                                               COLLOCATIONS,
                                               HARD_CONE_METHODS,
                                               METHODS,
                                               PHYSICS_METHODS,
                                               PRESETS,
                                               training_config,
)
from contact_estimator.training.trainer import Stage1Result, hard_cone_from, train_model, train_stage1

__all__ = ['COLLOCATIONS', 'HARD_CONE_METHODS', 'METHODS', 'PHYSICS_METHODS', 'PRESETS',
           'Stage1Result', 'hard_cone_from', 'train_model', 'train_stage1', 'training_config']
