"""physics.ode_solver.solve_tsit5 on problems with a closed-form solution."""
import numpy as np
import pytest

from contact_estimator.physics.ode_solver import solve_tsit5


def test_solver_on_exponential_decay():
    """Tsit5 on y' = -lam y (batched, exact solution known)."""
    lam = np.array([[1.0], [10.0], [100.0]])
    t = np.linspace(0, 1, 11)
    sol = solve_tsit5(lambda tt, y: -lam * y, np.ones((3, 1)), t, rtol=1e-10, atol=1e-12)
    assert sol.success
    np.testing.assert_allclose(sol.y[:, :, 0], np.exp(-lam * t[None, :]), rtol=1e-7, atol=1e-12)
    with pytest.raises(ValueError):
        solve_tsit5(lambda tt, y: y, np.ones((1, 1)), np.array([1.0, 0.5]))
