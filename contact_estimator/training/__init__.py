"""Training: one three-stage schedule for every model kind (`train_model`), and the trainer CLI."""
from contact_estimator.training.config import (
                                               COLLOCATIONS,
                                               METHODS,
                                               PHYSICS_METHODS,
                                               PRESETS,
                                               training_config,
)
from contact_estimator.training.trainer import train_model

__all__ = ['COLLOCATIONS', 'METHODS', 'PHYSICS_METHODS', 'PRESETS', 'train_model',
           'training_config']
