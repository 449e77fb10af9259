"""What a dynamic case run returns beside its time series and metrics."""
from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from spine_model.model.definition import ModelDefinition


@dataclass
class CaseRun:
    """The run of one dynamic case (whiplash, NBDL, lateral, rear impact)."""

    wall_seconds: float  # [s] the dynamic solve
    steps: int
    simulated_seconds: float  # [s]
    poses: pd.DataFrame  # body poses at the output times (the posture figures)
    definition: ModelDefinition  # what was built (the case's model.yaml)
    newton_iterations: int | None = None
    jacobians: int | None = None
    # the static rest state the run started from (whiplash with muscles: MuscleEquilibrium; rear
    # impact: the seated equilibrium), None if it started from the reference posture
    equilibrium: object | None = None
    run: dict | None = None  # the raw solver output (spine_model.mbs.simulate.run_dynamic)
    tonic: object | None = None  # volunteer cases with muscles: the TonicActivation
    rest: object | None = None  # volunteer cases with muscles: the muscle-held rest state
    max_force_ratio: float | None = None  # largest muscle force / maximum isometric force


@dataclass
class SeatedRun(CaseRun):
    """The seated rear impact (spine_model.cases.seat): a settling run, then the impact run."""

    wall_seconds_settling: float | None = None  # [s]
    wall_seconds_impact: float | None = None  # [s]
    settle_seconds: float | None = None  # [s] simulated settling time
    seat: object | None = None  # the Seat attachment (its contacts and geometry)
    theta_deg: float | None = None  # [deg] the turn of gravity and pulse into the occupant's frame
    settled_max_speed_m_s: float | None = None  # largest body speed at the end of the settling run
    seat_geometry: pd.DataFrame | None = None  # the seat outline per output time (seat.csv)
