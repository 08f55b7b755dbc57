"""Physics: the reduced LuGre contact model, its materials, forcing and ODE solver (ROS-free).

The lowest layer: it imports nothing of the package but `config`.
"""
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.lugre import (
                                             STATE_NAMES,
                                             PhysicsConfig,
                                             Trajectories,
                                             cone_margin,
                                             cone_violation,
                                             contact_forces,
                                             lugre_rhs,
                                             simulate,
)
from contact_estimator.physics.materials import (
                                             DESCRIPTOR_KEYS,
                                             TRAIN,
                                             ZERO_SHOT,
                                             Material,
                                             load_materials,
                                             lookup,
)
from contact_estimator.physics.ode_solver import Solution, solve_tsit5

__all__ = ['DESCRIPTOR_KEYS', 'STATE_NAMES', 'TRAIN', 'ZERO_SHOT', 'Forcing', 'Material',
           'PhysicsConfig', 'Solution', 'Trajectories', 'cone_margin', 'cone_violation',
           'contact_forces', 'load_materials', 'lookup', 'lugre_rhs', 'simulate', 'solve_tsit5']
