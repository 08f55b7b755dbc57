"""Physics: the reduced LuGre contact model, its materials, forcing and ODE solver (ROS-free).

The lowest layer: it imports nothing of the package but `config`.
"""
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.lugre import (
                                             F_REF,
                                             OMEGA_REF,
                                             STATE_NAMES,
                                             UNMODELLED_KINDS,
                                             PhysicsConfig,
                                             Trajectories,
                                             Unmodelled,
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
from contact_estimator.physics.pushes import Onset, PiecewiseLinear, simulate_rows

__all__ = ['DESCRIPTOR_KEYS', 'F_REF', 'OMEGA_REF', 'STATE_NAMES', 'TRAIN', 'UNMODELLED_KINDS',
           'ZERO_SHOT', 'Forcing', 'Material', 'Onset', 'PhysicsConfig', 'PiecewiseLinear',
           'Solution', 'Trajectories', 'Unmodelled', 'cone_margin', 'cone_violation',
           'contact_forces', 'load_materials', 'lookup', 'lugre_rhs', 'simulate', 'simulate_rows',
           'solve_tsit5']
