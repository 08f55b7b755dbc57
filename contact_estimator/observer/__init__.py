"""Online state observers of the contact dynamics (ROS-free, numpy / python floats, no torch):
the EKF on (delta, v, z, damping) with the learned or the classical LuGre process model, its
baselines, the NIS consistency monitor, and the held-out evaluation (`contact-estimator observer
eval`). Trained models come in as plain coefficients (models.dynamics.DynamicsModel
.process_coefficients), so nothing here imports torch or the training code."""
from contact_estimator.observer.adaptive_noise import NoiseAdapter
from contact_estimator.observer.ekf import CHANNELS, ContactEKF, Estimate, run_filter
from contact_estimator.observer.force import ForceInterpolator, z_step
from contact_estimator.observer.nis import NISMonitor, chi2_quantile, first_alarm, window_flags
from contact_estimator.observer.prior_check import PriorCheck
from contact_estimator.observer.process import (BASIS_NAMES, ProcessModel, ProcessNoise, initial_noise_guess,
                                                residual_basis)
from contact_estimator.observer.ukf import ContactUKF

__all__ = ['BASIS_NAMES', 'CHANNELS', 'ContactEKF', 'ContactUKF', 'Estimate', 'ForceInterpolator',
           'NISMonitor', 'NoiseAdapter', 'PriorCheck', 'ProcessModel', 'ProcessNoise', 'chi2_quantile', 'first_alarm',
           'initial_noise_guess', 'residual_basis', 'run_filter', 'window_flags', 'z_step']
