"""Fitting code the cervical and thoracolumbar calibrations share."""
from __future__ import annotations

from typing import Callable

import numpy as np
from scipy.optimize import least_squares

from spine_model.mbs.simulate import SimulationError

FAILED_TRIAL_RESIDUAL = 1e3
"""Residual [deg] of a trial the static solver cannot equilibrate: a bad trial, not a result; it
steers the optimiser away (the accepted values are solved again by the caller)."""


def multistart_log_fit(errors: Callable[[np.ndarray], np.ndarray], starts: list, lower: np.ndarray,
                       upper: np.ndarray, n_residuals: int) -> np.ndarray:
    """Bounded least squares of ``errors(values)`` over positive parameters, in log space, from
    each of ``starts`` (values, clipped inside the bounds); the best local optimum's values.
    Several starts because the ligament slacks make the problem multimodal (ligaments engaged or
    not within the load range)."""
    log_lower, log_upper = np.log(lower), np.log(upper)

    def residual(log_values):
        try:
            return errors(np.exp(log_values))
        except SimulationError:
            return np.full(n_residuals, FAILED_TRIAL_RESIDUAL)

    solution = None
    for start in starts:
        start = np.clip(np.log(start), log_lower + 1e-6, log_upper - 1e-6)
        trial = least_squares(residual, start, bounds=(log_lower, log_upper), x_scale=1.0, diff_step=1e-3,
                              xtol=1e-6, ftol=1e-8, max_nfev=60)
        if solution is None or trial.cost < solution.cost:
            solution = trial
    return np.exp(solution.x)
