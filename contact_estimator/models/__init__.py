"""Models: the networks, physics residuals and the trained contact model with its checkpoints."""
from contact_estimator.models.contact_model import ContactModel, Prediction
from contact_estimator.models.networks import ContactNet

__all__ = ['ContactModel', 'ContactNet', 'Prediction']
