"""The HYOID 1.2 muscle set as loads of the Exudyn model: muscle states 'passive' and 'active'.

State 'none' is no :class:`Musculature` at all (``BuildOptions(musculature=None)``).

Mechanics
- Muscles, parameters and paths: ``spine_model/model/data/muscles.csv`` (rows with ``included`` true) and
  ``muscle_paths.csv`` (global points at t = 0; see ``muscle_provenance.yaml``). Force law:
  :func:`spine_model.laws.muscle.muscle_force` (Hill type, rigid tendon), evaluated for all muscles at
  once; path kinematics and point forces as :mod:`spine_model.laws.muscle_paths` (straight segments,
  frictionless via points, tension equal along the path; point forces sum to zero).
- Application: for every free body that carries a path point, one force at the CG and one torque
  (both global frame) that hold the body's current resultant of its muscle point forces (torque =
  sum (point - CG) x force). A pre-step user function (``mbs.SetPreStepUserFunction``) sets them
  as load vectors once per time step from the body states at the start of the step (positions,
  rotation matrices, velocities, angular velocities, read from the coordinate vectors), after
  integrating the activation ODE (:func:`spine_model.laws.muscle.activation_derivative`) by one
  explicit Euler step. Only the first load evaluation (the initial accelerations, before the first
  pre-step) goes through load user functions, which that pre-step removes.
- Coupling ``'semi-implicit'`` (default): the muscle force is explicit (lagged by one step) except
  for its velocity dependence, which is linearised: per step, each muscle's damping coefficient
  c = dF/d(dL/dt) at the start-of-step state (force-velocity slope) is set on an Exudyn
  SpringDamper (stiffness 0) along every segment that joins two different bodies, and c times
  the segment's start-of-step lengthening rate is taken off the explicit tension. The tension
  over the step is then F(L_n, v_n) + c_n (v_{n+1} - v_n), with the damping integrated
  implicitly. ``'explicit'``: the whole force lagged by one step. Why: with the explicit
  force-velocity term, round-off in C1-C2 lateral bending grew by 1e8 within 10 ms once the
  activation passed about 0.15 (8.5 g, u_max 0.2, h = 0.1 ms; growth rate halved at 0.05 ms, and
  absent without the velocity term): a numerical instability of the explicit damping on the light
  upper vertebrae. The semi-implicit form removes it (tests/physics/test_musculature.py).
- Points on the ground-fixed base body (T1 in the whiplash cases; not in ``body_index``) stay at
  their global positions; a muscle with all its points there loads nothing. A driven base is a
  free body and takes its muscle loads like any other body.
- Per step, the tension [N] and activation [-] of every muscle are recorded;
  :meth:`Musculature.timeseries_columns` interpolates them to output times.

Excitation (:class:`ExcitationProfile`; all values overridable)
- 'passive': excitation held at the baseline u0 for the whole run.
- 'active' ("initially unaware occupant"): u0 until ``onset_s + latency_s``, then a linear ramp to
  ``level`` over ``rise_time_s``, then held; the same excitation for every muscle (non-selective
  reflex co-contraction; ASSUMPTION). With u0 = 0 the activation leaves its floor once u exceeds
  the minimum activation (1.5 ms after the latency with the defaults).
- Activation time constants, minimum activation, maximum contraction velocity:
  :class:`spine_model.laws.muscle.MuscleParameters` defaults (0.010 s / 0.040 s / 10 l_opt/s are OpenSim
  defaults, flagged there as recalled and unverified; minimum activation 0.01 is the .osim's value
  for all 72 muscles). Activation never drops below the minimum activation, as in OpenSim.

Rest state: the muscles pull at rest (passive fibre force plus the minimum activation), so the
upright posture is not an equilibrium; :func:`equilibrate` finds the static equilibrium with the
muscle loads included and returns the coordinates to start :func:`spine_model.mbs.simulate.run_dynamic`
from.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import exudyn as exu

from spine_model.mbs.builder import BuildOptions, build
from spine_model.laws import muscle as muscle_law
from spine_model.laws.muscle import MuscleParameters, activation_derivative, muscle_force
from spine_model.laws.muscle_paths import path_length
from spine_model.model.parameters import DATA_DIR, SACRUM_TABLE_NAME, ModelParameterError, ResolvedModel
from spine_model.mbs.simulate import SimulationError, static_coordinates, static_settings

MUSCLE_STATES = ("none", "passive", "active")
#: 'controlled': the closed-loop neck-muscle controller (:class:`NeckController`) on top of a tonic
#: activation that holds the head under gravity (:func:`tonic_activation`); an option of the
#: bench-top cases, the default of the NBDL and lateral volunteer cases.
CONTROLLED = "controlled"


@dataclass(frozen=True)
class ExcitationProfile:
    """Neural excitation u(t) [-] of the muscles. Every value is an ASSUMPTION (no source for
    neck-muscle reflex timing or level exists in the repository or ../shared; checked
    ../shared/notes/literature.md, the seed paper, ../shared/reference_sources)."""

    # [-] u0, both states. ASSUMPTION 0.0: the paper's "passive musculature" has passive properties
    # only (no neural drive); the activation then rests at the .osim's minimum activation 0.01.
    baseline: float = 0.0
    # [s] pulse onset; the bench-top triangular pulse starts at t = 0
    onset_s: float = 0.0
    # [s] reflex latency after pulse onset. ASSUMPTION without a source in this project (no reflex
    # timing data in the repository or ../shared); its effect is shown by the latency sensitivity
    # runs (config muscles.latency_sensitivity_ms)
    latency_s: float = 0.070
    # [s] linear ramp of the excitation from baseline to level. ASSUMPTION
    rise_time_s: float = 0.030
    # [-] excitation after the ramp, every muscle. ASSUMPTION: a moderate co-contraction; at 1.0 the
    # 72 HYOID muscles (sum of max isometric forces 6233 N) would load the spine with several kN
    level: float = 0.2

    def __post_init__(self):
        for name in ("baseline", "level"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"excitation {name} must lie in [0, 1], got {value}")
        if self.latency_s < 0.0 or self.rise_time_s < 0.0:
            raise ValueError(f"excitation latency_s and rise_time_s must be >= 0, got "
                             f"{self.latency_s}, {self.rise_time_s}")

    def excitation(self, t: float, state: str) -> float:
        """u(t) [-] for muscle state 'passive' (baseline always) or 'active' (reflex ramp)."""
        if state == "passive":
            return self.baseline
        start = self.onset_s + self.latency_s
        if t <= start:
            return self.baseline
        if self.rise_time_s == 0.0 or t >= start + self.rise_time_s:
            return self.level
        return self.baseline + (self.level - self.baseline) * (t - start) / self.rise_time_s


class _ArrayParameters:
    """Duck-typed :class:`MuscleParameters` with one array entry per muscle, so that
    :func:`spine_model.laws.muscle.muscle_force` (array-capable) evaluates all muscles in one call."""

    def __init__(self, parameters: list[MuscleParameters]):
        for name in ("max_isometric_force", "optimal_fibre_length", "tendon_slack_length",
                     "pennation_at_optimal", "max_contraction_velocity", "fibre_damping"):
            setattr(self, name, np.array([getattr(p, name) for p in parameters], dtype=float))
        self.fibre_thickness = self.optimal_fibre_length * np.sin(self.pennation_at_optimal)
        # products that tabulated_muscle_force needs at every call, formed once (same values)
        self.fibre_thickness_squared = self.fibre_thickness ** 2                                # [m^2]
        self.velocity_scale = self.max_contraction_velocity * self.optimal_fibre_length         # [m/s]
        self.has_fibre_damping = bool(np.any(self.fibre_damping != 0.0))


#: Samples per curve of the tabulated Millard curves (uniform over the Bezier domain). Linear
#: interpolation error of each curve against the exact evaluation (7x finer check grid) <= 1.3e-7;
#: the MTU force stays within 1e-6 F_max of muscle.muscle_force (tests/physics/test_musculature.py).
CURVE_SAMPLES = 20001


class _TabulatedCurve:
    """A :class:`spine_model.laws.muscle.BezierCurve` sampled exactly (``evaluate_curve``) on a uniform
    grid and linearly interpolated; outside the domain the curve's own linear extrapolation."""

    def __init__(self, curve, samples: int = CURVE_SAMPLES):
        self.curve = curve
        self.x = np.linspace(curve.x_min, curve.x_max, samples)
        self.y = np.asarray(muscle_law.evaluate_curve(curve, self.x), dtype=float)
        self.dydx = np.gradient(self.y, self.x)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        c = self.curve
        # np.interp returns left / right beyond the table: the extrapolation itself where the end
        # slope is 0 (all three Millard curves on the left, two of them on the right)
        y = np.interp(x, self.x, self.y, left=c.y_left if c.slope_left == 0.0 else None,
                      right=c.y_right if c.slope_right == 0.0 else None)
        if c.slope_left != 0.0:
            y = np.where(x < c.x_min, c.y_left + c.slope_left * (x - c.x_min), y)
        if c.slope_right != 0.0:
            y = np.where(x > c.x_max, c.y_right + c.slope_right * (x - c.x_max), y)
        return y

    def slope(self, x: np.ndarray) -> np.ndarray:
        c = self.curve
        return np.interp(x, self.x, self.dydx, left=c.slope_left, right=c.slope_right)


_TABLES: dict = {}


def _tables() -> dict:
    if not _TABLES:
        _TABLES.update(active=_TabulatedCurve(muscle_law.ACTIVE_FORCE_LENGTH_CURVE),
                       passive=_TabulatedCurve(muscle_law.FIBRE_FORCE_LENGTH_CURVE),
                       velocity=_TabulatedCurve(muscle_law.FORCE_VELOCITY_CURVE))
    return _TABLES


def tabulated_muscle_force(mtu_length, mtu_velocity, activation, params: _ArrayParameters,
                           with_damping: bool = False):
    """:func:`spine_model.laws.muscle.muscle_force` for arrays of muscles with the three curves
    tabulated (:data:`CURVE_SAMPLES`); same formula, about 50x faster. [N], never negative.
    ``with_damping``: also return dF/d(mtu_velocity) [N s/m] at the same state (0 where the force
    is 0), from the tabulated slope of the force-velocity curve."""
    tables = _tables()
    length = np.asarray(mtu_length, dtype=float)
    along = length - params.tendon_slack_length
    lm = np.sqrt(along * along + params.fibre_thickness_squared)
    with np.errstate(invalid="ignore"):  # a non-finite state gives non-finite forces, reported by the caller
        cos_a = np.divide(along, lm, out=np.zeros(np.shape(lm)), where=lm > 0.0)
    cos_a = np.minimum(np.maximum(cos_a, -1.0), 1.0)
    l_norm = lm / params.optimal_fibre_length
    v_norm = np.asarray(mtu_velocity, dtype=float) * cos_a / params.velocity_scale
    a = np.minimum(np.maximum(np.asarray(activation, dtype=float), 0.0), 1.0)
    active_length = tables["active"](l_norm)
    fibre = a * active_length * tables["velocity"](v_norm) + tables["passive"](l_norm)
    if params.has_fibre_damping:
        fibre = fibre + params.fibre_damping * v_norm
    force = params.max_isometric_force * fibre * cos_a
    taut = length > params.tendon_slack_length
    force_out = np.where(taut, np.maximum(force, 0.0), 0.0)
    if not with_damping:
        return force_out
    dv = cos_a / params.velocity_scale  # d v_norm / d v_MTU
    damping = params.max_isometric_force * cos_a * dv * (a * active_length * tables["velocity"].slope(v_norm)
                                                         + params.fibre_damping)
    return force_out, np.where(taut & (force > 0.0), np.maximum(damping, 0.0), 0.0)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise a x b of (..., 3) arrays: the products and differences of np.cross (the same
    numbers), without its axis handling, which costs more than the arithmetic at this size."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a1 * b2 - a2 * b1
    out[..., 1] = a2 * b0 - a0 * b2
    out[..., 2] = a0 * b1 - a1 * b0
    return out


def _product_terms(terms: list[list[tuple[float, int, int]]]) -> tuple[np.ndarray, ...]:
    """Index and sign arrays of sums of signed products x_i y_j, one sum per output component:
    (first, second, ... column of flat (i * 4 + j) indices, signs) for :class:`_RigidBodyStates`."""
    count = len(terms[0])
    columns = [np.array([row[k][1] * 4 + row[k][2] for row in terms]) for k in range(count)]
    signs = [np.array([row[k][0] for row in terms]) for k in range(count)]
    return tuple(columns), tuple(signs)


# R = I + 2 (sum of two signed products e_i e_j) per entry (row-major), Euler parameters e0..e3:
# R00 = 1 - 2 (e3^2 + e2^2), R01 = 2 (e2 e1 - e3 e0), ... (the entries of Exudyn's EP2RotationMatrix)
_ROTATION_TERMS = _product_terms([
    [(-1.0, 3, 3), (-1.0, 2, 2)], [(-1.0, 3, 0), (1.0, 2, 1)], [(1.0, 3, 1), (1.0, 2, 0)],
    [(1.0, 3, 0), (1.0, 2, 1)], [(-1.0, 3, 3), (-1.0, 1, 1)], [(-1.0, 1, 0), (1.0, 3, 2)],
    [(-1.0, 2, 0), (1.0, 3, 1)], [(1.0, 1, 0), (1.0, 3, 2)], [(-1.0, 2, 2), (-1.0, 1, 1)]])
# omega = G(e) de/dt, G = 2 [[-e1, e0, -e3, e2], [-e2, e3, e0, -e1], [-e3, -e2, e1, e0]]: products e_i de_j/dt
_OMEGA_TERMS = _product_terms([
    [(-1.0, 1, 0), (1.0, 0, 1), (-1.0, 3, 2), (1.0, 2, 3)],
    [(-1.0, 2, 0), (1.0, 3, 1), (1.0, 0, 2), (-1.0, 1, 3)],
    [(-1.0, 3, 0), (-1.0, 2, 1), (1.0, 1, 2), (1.0, 0, 3)]])


def _signed_sum(products: np.ndarray, terms) -> np.ndarray:
    """sum_k sign_k products[..., column_k], added left to right (products (..., 16))."""
    columns, signs = terms
    total = products[..., columns[0]] * signs[0]
    for column, sign in zip(columns[1:], signs[1:]):
        total = total + products[..., column] * sign
    return total


class _RigidBodyStates:
    """Position, rotation matrix (body -> global), velocity and angular velocity (global) of the CG
    of Exudyn rigid bodies with Euler-parameter nodes at their CGs (``CreateRigidBody``), for all
    bodies from the coordinate vectors: the numbers of Exudyn's own outputs (``GetObjectOutputBody``;
    the same products and sums, so the same bits; tests/physics/test_musculature_coupling.py) without four
    output calls per body. Arrays with one row more than bodies (the ground last: r = 0, R = I,
    v = w = 0). Call after ``mbs.Assemble()``."""

    def __init__(self, mbs, objects: list[int]):
        nodes = [mbs.GetObjectParameter(o, "nodeNumber") for o in objects]
        kinds = {mbs.GetNode(n)["nodeType"] for n in nodes}
        if kinds != {"RigidBodyEP"}:
            raise ModelParameterError(f"musculature: rigid bodies with Euler-parameter nodes expected, got {kinds}")
        first = np.array([mbs.GetNodeODE2Index(n) for n in nodes])
        self._index = first[:, None] + np.arange(7)  # (nb, 7): position (3), Euler parameters (4)
        self._reference = np.array([mbs.GetNodeParameter(n, "referenceCoordinates") for n in nodes], dtype=float)
        self._identity = np.eye(3).ravel()

    def pose(self, coordinates: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(r, R) from the system's ODE2 coordinates (..., n): (..., nb + 1, 3), (..., nb + 1, 3, 3)."""
        q = self._reference + np.asarray(coordinates)[..., self._index]
        batch, nb = q.shape[:-2], q.shape[-2]
        r = np.zeros(batch + (nb + 1, 3))
        r[..., :nb, :] = q[..., :3]
        e = q[..., 3:]
        R = np.empty(batch + (nb + 1, 9))
        R[..., :nb, :] = 2.0 * _signed_sum((e[..., :, None] * e[..., None, :]).reshape(batch + (nb, 16)),
                                           _ROTATION_TERMS) + self._identity
        R[..., nb, :] = self._identity
        return r, R.reshape(batch + (nb + 1, 3, 3))

    def __call__(self, mbs, configuration=exu.ConfigurationType.Current):
        """(r, R, v, w) of the bodies in ``configuration``."""
        coordinates = np.asarray(mbs.systemData.GetODE2Coordinates(configuration=configuration))
        r, R = self.pose(coordinates)
        e = self._reference[:, 3:] + coordinates[self._index[:, 3:]]
        q_t = np.asarray(mbs.systemData.GetODE2Coordinates_t(configuration=configuration))[self._index]
        nb = len(q_t)
        v, w = np.zeros((nb + 1, 3)), np.zeros((nb + 1, 3))
        v[:nb] = q_t[:, :3]
        w[:nb] = 2.0 * _signed_sum((e[:, :, None] * q_t[:, None, 3:]).reshape(nb, 16), _OMEGA_TERMS)
        return r, R, v, w


def load_muscle_tables(data_dir: Path = DATA_DIR) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(muscles, paths): the included muscles of muscles.csv and their points of muscle_paths.csv."""
    muscles = pd.read_csv(data_dir / "muscles.csv", dtype={"included": str, "note": str}, keep_default_na=False)
    muscles = muscles[muscles["included"].str.lower() == "true"].reset_index(drop=True)
    paths = pd.read_csv(data_dir / "muscle_paths.csv")
    return muscles, paths


def muscle_parameters(row) -> MuscleParameters:
    """The Hill-law parameters of one row of a muscle table (muscles.csv layout)."""
    return MuscleParameters(float(row.max_isometric_force_N), float(row.optimal_fibre_length_m),
                            float(row.tendon_slack_length_m), float(row.pennation_at_optimal_rad))


def muscle_path_rows(paths: pd.DataFrame, name: str) -> pd.DataFrame:
    """The path points of muscle ``name`` (muscle_paths.csv layout), ordered origin to insertion."""
    return paths[paths["muscle"] == name].sort_values("point_index")


def muscle_path_points(paths: pd.DataFrame, name: str) -> np.ndarray:
    """(n, 3) global points [m] at t = 0 of muscle ``name``, ordered origin to insertion."""
    return muscle_path_rows(paths, name)[["x_m", "y_m", "z_m"]].to_numpy(float)


def load_thoracolumbar_muscle_tables(data_dir: Path = DATA_DIR) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(muscles, paths) of the thoracolumbar erector spinae (iliocostalis, longissimus) and multifidus
    derived from MyoTorso by derivation/thoracolumbar_muscles.py (thoracolumbar_muscles.csv,
    thoracolumbar_muscle_paths.csv; see thoracolumbar_muscle_provenance.yaml), same layout as
    :func:`load_muscle_tables`; the tables' body 'sacrum' is the model's S1."""
    muscles = pd.read_csv(data_dir / "thoracolumbar_muscles.csv", dtype={"included": str, "note": str},
                          keep_default_na=False)
    muscles = muscles[muscles["included"].str.lower() == "true"].reset_index(drop=True)
    paths = pd.read_csv(data_dir / "thoracolumbar_muscle_paths.csv").replace({"body": {SACRUM_TABLE_NAME: "S1"}})
    return muscles, paths


class Musculature:
    """Muscle loads for :func:`spine_model.mbs.builder.build` (``BuildOptions(musculature=...)``).

    ``state``: 'passive' or 'active' ('none' = no Musculature). ``excitation``: the excitation
    profile (default :class:`ExcitationProfile`). ``names``: optional subset of muscle names.
    ``muscles`` / ``paths``: tables as :func:`load_muscle_tables` returns (default: the package
    data). ``exact_curves``: evaluate the Bezier curves exactly (:func:`spine_model.laws.muscle.muscle_force`,
    about 50x slower) instead of the tabulated curves (:func:`tabulated_muscle_force`).
    ``coupling``: 'semi-implicit' (default) or 'explicit' (see the module doc).
    ``minimum_activation``: activation floor [-] (default the .osim's 0.01; at rest it gives
    about 58 N of the 86 N total resting tension, the passive fibre force the other 28 N).
    One instance serves one system at a time: :meth:`attach` resets its state and records.
    """

    def __init__(self, model: ResolvedModel, state: str, excitation: ExcitationProfile | None = None,
                 names: list[str] | None = None, muscles: pd.DataFrame | None = None,
                 paths: pd.DataFrame | None = None, exact_curves: bool = False, coupling: str = "semi-implicit",
                 minimum_activation: float | None = None, controller: "NeckController | None" = None):
        if state not in ("passive", "active", CONTROLLED):
            raise ValueError(f"muscle state must be 'passive', 'active' or '{CONTROLLED}' ('none' = no Musculature), "
                             f"got {state!r}")
        if (state == CONTROLLED) != (controller is not None):
            raise ValueError(f"musculature: state '{CONTROLLED}' needs a controller, and only it takes one")
        self.controller = controller
        self.model = model
        self.state = state
        self.exact_curves = exact_curves
        if coupling not in ("semi-implicit", "explicit"):
            raise ValueError(f"musculature coupling must be 'semi-implicit' or 'explicit', got {coupling!r}")
        self.coupling = coupling
        self.excitation = excitation if excitation is not None else ExcitationProfile()
        if muscles is None or paths is None:
            default_muscles, default_paths = load_muscle_tables()
            muscles = default_muscles if muscles is None else muscles
            paths = default_paths if paths is None else paths
        if names is not None:
            unknown = sorted(set(names) - set(muscles["name"]))
            if unknown:
                raise ModelParameterError(f"musculature: unknown muscles {unknown}")
            muscles = muscles[muscles["name"].isin(names)].reset_index(drop=True)
        self.names: list[str] = list(muscles["name"])
        if not self.names:
            raise ModelParameterError("musculature: no muscle selected")
        self.parameters = [muscle_parameters(r) for r in muscles.itertuples()]
        self._array_parameters = _ArrayParameters(self.parameters)
        first = self.parameters[0]
        if any((p.activation_time_constant, p.deactivation_time_constant, p.minimum_activation)
               != (first.activation_time_constant, first.deactivation_time_constant, first.minimum_activation)
               for p in self.parameters):
            raise ModelParameterError("musculature: activation constants must be equal for all muscles")
        self.tau_activation = first.activation_time_constant      # [s]
        self.tau_deactivation = first.deactivation_time_constant  # [s]
        # [-] .osim minimum_activation (0.01, all 72 muscles) unless overridden
        self.minimum_activation = first.minimum_activation if minimum_activation is None else float(minimum_activation)
        if not 0.0 <= self.minimum_activation < 1.0:
            raise ValueError(f"minimum_activation must lie in [0, 1), got {self.minimum_activation}")

        point_body, point_global, seg_a, seg_b, seg_muscle = [], [], [], [], []
        for m, name in enumerate(self.names):
            rows = muscle_path_rows(paths, name)
            if len(rows) < 2:
                raise ModelParameterError(f"muscle_paths.csv: muscle {name} has {len(rows)} points (>= 2 needed)")
            points = rows[["x_m", "y_m", "z_m"]].to_numpy(float)
            try:
                path_length(points)  # rejects degenerate segments
            except ValueError as error:
                raise ModelParameterError(f"muscle_paths.csv: muscle {name}: {error}") from None
            start = len(point_body)
            point_body.extend(rows["body"].astype(str))
            point_global.extend(points)
            for k in range(len(rows) - 1):
                seg_a.append(start + k)
                seg_b.append(start + k + 1)
                seg_muscle.append(m)
        self.point_body = point_body
        self.point_global0 = np.array(point_global)
        self._seg_a, self._seg_b = np.array(seg_a), np.array(seg_b)
        self._seg_muscle = np.array(seg_muscle)
        self._first_segment = np.searchsorted(self._seg_muscle, np.arange(len(self.names)))  # segments per muscle are contiguous
        self.rest_activation = float(np.clip(self.excitation.baseline, self.minimum_activation, 1.0))
        self.extensor_sign = None  # (M,) +1 extensor / -1 flexor, set by set_tonic_activation
        self._bound = None
        self._reset()

    # ------------------------------------------------------------------ geometry and forces
    def bind(self, free_bodies: list[str], cg: dict[str, np.ndarray]) -> None:
        """Map path points onto the free bodies (local = global - CG) and the ground (others in cg)."""
        missing = sorted({b for b in self.point_body if b not in cg})
        if missing:
            users = sorted({n for n, b in zip(self._point_muscle_names(), self.point_body) if b in missing})
            raise ModelParameterError(f"musculature: bodies {missing} are not in the model but carry points of "
                                      f"{users}; select muscles with names=... or build those bodies")
        slots = {b: i for i, b in enumerate(free_bodies)}
        ground = len(free_bodies)
        self._free = list(free_bodies)
        self._cg = {b: np.asarray(cg[b], dtype=float) for b in cg}
        self._point_slot = np.array([slots.get(b, ground) for b in self.point_body])
        on_free = self._point_slot < ground
        self._point_local = self.point_global0.copy()
        self._point_local[on_free] -= np.array([self._cg[b] for b, f in zip(self.point_body, on_free) if f]).reshape(-1, 3)
        self._body_incidence = np.zeros((ground, len(self.point_body)))
        self._body_incidence[self._point_slot[on_free], np.nonzero(on_free)[0]] = 1.0
        self.loaded_bodies = [b for i, b in enumerate(free_bodies) if np.any(self._point_slot == i)]
        # segments joining two different bodies (their length can change)
        self._seg_cross = (self._point_slot[self._seg_a] != self._point_slot[self._seg_b]).astype(float)
        self._bound = (tuple(free_bodies), ground)

    def _point_muscle_names(self) -> list[str]:
        counts = np.bincount(self._seg_muscle, minlength=len(self.names)) + 1
        return [n for n, c in zip(self.names, counts) for _ in range(c)]

    def _evaluate(self, r, R, v, w, activation, split_damping: bool = False):
        """Tensions (M,) and per-free-body force (nb, 3) and torque (nb, 3) for body-frame
        origins r, rotations R, velocities v, angular velocities w (global) per slot (nb + 1 with
        the ground last: r = 0, R = I, v = w = 0). ``split_damping``: also return the damping
        coefficients (M,) and apply, per cross-body segment, the tension minus damping x the
        segment's lengthening rate (the rest is the SpringDamper's, see the module doc)."""
        slot = self._point_slot
        arm = np.einsum("pij,pj->pi", R[slot], self._point_local)
        points = r[slot] + arm
        velocities = v[slot] + _cross(w[slot], arm)
        d = points[self._seg_b] - points[self._seg_a]
        seg_length = np.sqrt(np.add.reduce(d * d, axis=1))  # np.linalg.norm(d, axis=1), without its checks
        e = d / seg_length[:, None]
        n = len(self.names)
        length = np.bincount(self._seg_muscle, seg_length, minlength=n)
        seg_rate = np.einsum("si,si->s", e, velocities[self._seg_b] - velocities[self._seg_a])
        rate = np.bincount(self._seg_muscle, seg_rate, minlength=n)
        damping = None
        if split_damping:
            tension, damping = tabulated_muscle_force(length, rate, activation, self._array_parameters, with_damping=True)
            if self.exact_curves:
                tension = np.asarray(muscle_force(length, rate, activation, self._array_parameters), dtype=float)
            seg_tension = tension[self._seg_muscle] - damping[self._seg_muscle] * seg_rate * self._seg_cross
        else:
            if self.exact_curves:
                tension = np.asarray(muscle_force(length, rate, activation, self._array_parameters), dtype=float)
            else:
                tension = tabulated_muscle_force(length, rate, activation, self._array_parameters)
            seg_tension = tension[self._seg_muscle]
        # point forces: +T e at the start of each segment, -T e at its end (each point starts and
        # ends at most one segment of its path, so the fancy-index updates do not collide)
        segment_forces = seg_tension[:, None] * e
        point_forces = np.zeros((len(self.point_body), 3))
        point_forces[self._seg_a] = segment_forces
        point_forces[self._seg_b] -= segment_forces
        forces = self._body_incidence @ point_forces
        torques = self._body_incidence @ _cross(arm, point_forces)
        return tension, forces, torques, length, rate, damping

    def _static_loads(self, r, R, activation) -> tuple[np.ndarray, np.ndarray]:
        """Per-free-body force and torque (K, nb, 3) at rest (zero velocities) in K poses (r (K, nb + 1,
        3), R (K, nb + 1, 3, 3), the ground last) with activations (K, M) or (M,): :meth:`_evaluate`
        without velocities, for many poses at once (the finite-difference Jacobian of the static
        solve, :class:`StaticMuscleLoads`). The arithmetic of a pose does not depend on K, so a
        pose alone and among others gives the same numbers (the differences are consistent)."""
        slot, local = self._point_slot, self._point_local
        Rs = R[:, slot]  # (K, P, 3, 3)
        arm = Rs[..., 0] * local[:, None, 0] + Rs[..., 1] * local[:, None, 1] + Rs[..., 2] * local[:, None, 2]
        points = r[:, slot] + arm
        d = points[:, self._seg_b] - points[:, self._seg_a]
        seg_length = np.sqrt(np.add.reduce(d * d, axis=2))
        e = d / seg_length[..., None]
        length = np.add.reduceat(seg_length, self._first_segment, axis=1)  # (K, M)
        if self.exact_curves:
            tension = np.asarray(muscle_force(length, 0.0, activation, self._array_parameters), dtype=float)
        else:
            tension = tabulated_muscle_force(length, 0.0, activation, self._array_parameters)
        segment_forces = tension[:, self._seg_muscle, None] * e
        point_forces = np.zeros(points.shape)
        point_forces[:, self._seg_a] = segment_forces
        point_forces[:, self._seg_b] -= segment_forces
        return self._body_incidence @ point_forces, self._body_incidence @ _cross(arm, point_forces)

    def _slot_arrays(self, positions, rotations, velocities=None, angular_velocities=None):
        nb = len(self._free)
        r, R = np.zeros((nb + 1, 3)), np.tile(np.eye(3), (nb + 1, 1, 1))
        v, w = np.zeros((nb + 1, 3)), np.zeros((nb + 1, 3))
        for i, body in enumerate(self._free):
            r[i] = positions[body]
            R[i] = rotations[body]
            if velocities is not None:
                v[i] = velocities[body]
            if angular_velocities is not None:
                w[i] = angular_velocities[body]
        return r, R, v, w

    def body_loads(self, positions: dict, rotations: dict, velocities: dict | None = None,
                   angular_velocities: dict | None = None, activation=None) -> dict:
        """Muscle loads at a pose (after :meth:`bind` / :meth:`attach`): positions [m] of the free
        bodies' CGs, rotation matrices (body -> global), optional velocities [m/s] and angular
        velocities [rad/s, global] (default 0), activation [-] (scalar or per muscle; default the
        rest activation). Returns {'tension' (M,), 'force': {body: (3,)}, 'torque': {body: (3,)},
        'length', 'rate'}; bodies without muscle points get zeros."""
        if self._bound is None:
            raise RuntimeError("Musculature.body_loads: call bind() or attach() first")
        a = self.rest_activation if activation is None else activation
        a = np.broadcast_to(np.asarray(a, dtype=float), (len(self.names),))
        tension, forces, torques, length, rate, _ = self._evaluate(
            *self._slot_arrays(positions, rotations, velocities, angular_velocities), a)
        return {"tension": tension, "force": {b: forces[i] for i, b in enumerate(self._free)},
                "torque": {b: torques[i] for i, b in enumerate(self._free)}, "length": length, "rate": rate}

    def set_tonic_activation(self, activation: np.ndarray, extensor_sign: np.ndarray,
                             lateral_sign: np.ndarray | None = None) -> None:
        """Rest activation per muscle (the tonic activation of :func:`tonic_activation`) and the
        role of each muscle used by the controller: sagittal (+1 extensor, -1 flexor) and lateral
        (+1 left bender, -1 right bender; default 0: no lateral loop)."""
        activation = np.asarray(activation, dtype=float)
        if activation.shape != (len(self.names),) or np.any(activation < self.minimum_activation - 1e-12) \
                or np.any(activation > 1.0):
            raise ValueError(f"tonic activation: expected {len(self.names)} values in [{self.minimum_activation}, 1]")
        self.rest_activation = activation
        self.extensor_sign = np.asarray(extensor_sign, dtype=float)
        self.lateral_sign = np.zeros(len(self.names)) if lateral_sign is None else np.asarray(lateral_sign, dtype=float)
        self._activation = np.full(len(self.names), activation)

    # ------------------------------------------------------------------ Exudyn coupling
    def _reset(self) -> None:
        self._activation = np.full(len(self.names), self.rest_activation)
        self._state_time = None  # time of the state the cache was computed from
        self._records_t: list[float] = []
        self._records_tension: list[np.ndarray] = []
        self._records_activation: list[np.ndarray] = []
        self._forces = None
        self._torques = None
        self._mbs = None
        self._dampers = []
        self._loads = []
        self._load_vectors = False  # True once the pre-step sets the muscle loads as load vectors
        self._state_reader = None
        if self.controller is not None:
            self.controller.reset()

    def attach(self, mbs, body_index: dict[str, int], cg: dict[str, np.ndarray], keep_alive: list) -> None:
        """Add one force and one torque load (global frame, at the CG) per free body that carries
        a muscle point, and the pre-step function that refreshes them (called by the builder
        after all other elements, before ``mbs.Assemble()``). Resets activation and records."""
        if mbs.GetPreStepUserFunction() not in (None, 0):  # Exudyn returns 0 when unset
            raise ModelParameterError("musculature: the system already has a pre-step user function")
        self.bind(list(body_index), cg)
        self._reset()
        self._mbs = mbs
        self._object = [body_index[b] for b in self._free]
        slots = {b: i for i, b in enumerate(self._free)}

        def initial_load(mbs_, t, load_vector, i, kind):
            # only the first load evaluation (initial accelerations at t = 0, before the first
            # pre-step) calls this: the first pre-step replaces these user functions by load vectors
            if self._state_time is None:
                self._update(mbs_, 0.0)
            return (self._forces if kind == "force" else self._torques)[i].tolist()

        self._loads = []  # (force load, torque load, slot) per loaded body
        for body in self.loaded_bodies:
            i = slots[body]

            def force(mbs_, t, load_vector, i=i):
                return initial_load(mbs_, t, load_vector, i, "force")

            def torque(mbs_, t, load_vector, i=i):
                return initial_load(mbs_, t, load_vector, i, "torque")

            keep_alive.extend([force, torque])
            force_load = mbs.CreateForce(name=f"muscles_force_{body}", itemNumber=body_index[body],
                                         loadVector=[0.0, 0.0, 0.0], bodyFixed=False, loadVectorUserFunction=force)
            torque_load = mbs.CreateTorque(name=f"muscles_torque_{body}", itemNumber=body_index[body],
                                           loadVector=[0.0, 0.0, 0.0], bodyFixed=False, loadVectorUserFunction=torque)
            self._loads.append((force_load, torque_load, i))  # Exudyn's LoadIndex: set faster than an int

        self._dampers = []  # (SpringDamper object, muscle index)
        self._damper_objects = []
        if self.coupling == "semi-implicit":
            ground = None
            for s in np.nonzero(self._seg_cross)[0]:
                items = []
                for p in (self._seg_a[s], self._seg_b[s]):
                    if self._point_slot[p] < len(self._free):
                        items.append(self._object[self._point_slot[p]])
                    else:
                        if ground is None:
                            ground = mbs.CreateGround(name="muscles_ground", referencePosition=[0.0, 0.0, 0.0])
                        items.append(ground)
                length0 = float(np.linalg.norm(self.point_global0[self._seg_b[s]] - self.point_global0[self._seg_a[s]]))
                damper = mbs.CreateSpringDamper(
                    name=f"muscle_damping_{self.names[self._seg_muscle[s]]}_{s}", itemNumbers=items,
                    localPosition0=list(self._point_local[self._seg_a[s]]),
                    localPosition1=list(self._point_local[self._seg_b[s]]),
                    referenceLength=length0, stiffness=0.0, damping=0.0, show=False)
                self._dampers.append((int(damper), int(self._seg_muscle[s])))
                self._damper_objects.append(damper)  # Exudyn's ObjectIndex: set faster than an int
        self._damper_muscle = np.array([m for _, m in self._dampers], dtype=int)
        self._damping_set = np.zeros(len(self._dampers))  # the value each damper holds (created with 0)

        def pre_step(mbs_, t):
            # called with t = end of the step to come; the state is still the start of the step
            if not self._load_vectors:
                # from now on the loads are constant vectors per step, set by _update: a Python call
                # per load and residual evaluation cost more than the muscle law itself
                for force_load, torque_load, _ in self._loads:
                    mbs_.SetLoadParameter(force_load, "loadVectorUserFunction", 0)
                    mbs_.SetLoadParameter(torque_load, "loadVectorUserFunction", 0)
                self._load_vectors = True
            self._update(mbs_, mbs_.systemData.GetTime(exu.ConfigurationType.StartOfStep))
            return True

        keep_alive.append(pre_step)
        mbs.SetPreStepUserFunction(pre_step)

    def _read_states(self, mbs):
        if self._state_reader is None:  # the coordinate indices exist once the system is assembled
            self._state_reader = _RigidBodyStates(mbs, self._object)
        return self._state_reader(mbs)

    def _update(self, mbs, state_time: float) -> None:
        """Advance the activation to ``state_time`` (explicit Euler from the last update, with the
        excitation of the last update) and recompute the loads from the current body states."""
        if self._state_time is not None and state_time > self._state_time:
            dt = state_time - self._state_time
            u = (self.controller.excitation(self, self._state_time) if self.controller is not None
                 else self.excitation.excitation(self._state_time, self.state))
            self._activation = np.clip(self._activation + dt * activation_derivative(
                self._activation, u, self.tau_activation, self.tau_deactivation, self.minimum_activation),
                self.minimum_activation, 1.0)
        elif self._state_time is not None and state_time < self._state_time:
            raise SimulationError(f"musculature: time went back from {self._state_time} to {state_time} s "
                                  "(rejected step?); the explicit muscle state cannot be rewound")
        split = self.coupling == "semi-implicit"
        states = self._read_states(mbs)
        tension, forces, torques, length, _, damping = self._evaluate(*states, self._activation, split_damping=split)
        if self.controller is not None:
            self.controller.record(self, float(state_time), states, length)
        if not np.all(np.isfinite(tension)):
            raise SimulationError(f"musculature: non-finite muscle force at t = {state_time} s")
        self._forces, self._torques = forces, torques
        if self._load_vectors:
            for force_load, torque_load, i in self._loads:
                mbs.SetLoadParameter(force_load, "loadVector", forces[i].tolist())
                mbs.SetLoadParameter(torque_load, "loadVector", torques[i].tolist())
        if split and self._dampers:
            values = damping[self._damper_muscle]
            listed = values.tolist()
            for k in np.flatnonzero(values != self._damping_set).tolist():  # a slack muscle keeps its 0
                mbs.SetObjectParameter(self._damper_objects[k], "damping", listed[k])
            self._damping_set = values
        if self._records_t and state_time <= self._records_t[-1]:  # same state again: replace
            self._records_tension[-1], self._records_activation[-1] = tension, self._activation.copy()
        else:
            self._records_t.append(float(state_time))
            self._records_tension.append(tension)
            self._records_activation.append(self._activation.copy())
        self._state_time = float(state_time)

    # ------------------------------------------------------------------ results
    def records(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(time [s] (n,), tension [N] (n, M), activation [-] (n, M)) at every update (per step).
        After a run, the final state is added on first call (the last pre-step precedes it)."""
        if self._mbs is not None and self._state_time is not None:
            final = self._mbs.systemData.GetTime(exu.ConfigurationType.Current)
            if final > self._state_time:
                self._update(self._mbs, final)
        if not self._records_t:
            return np.zeros(0), np.zeros((0, len(self.names))), np.zeros((0, len(self.names)))
        return (np.array(self._records_t), np.array(self._records_tension), np.array(self._records_activation))

    def timeseries_columns(self, time_s) -> pd.DataFrame:
        """Columns muscle_force_<name>_N and muscle_activation_<name> at ``time_s`` [s] (linear
        interpolation of the per-step records)."""
        t, tension, activation = self.records()
        time_s = np.asarray(time_s, dtype=float)
        if len(t) == 0:
            raise RuntimeError("Musculature.timeseries_columns: no records (run the system first)")
        columns = {}
        for m, name in enumerate(self.names):
            columns[f"muscle_force_{name}_N"] = np.interp(time_s, t, tension[:, m])
        for m, name in enumerate(self.names):
            columns[f"muscle_activation_{name}"] = np.interp(time_s, t, activation[:, m])
        return pd.DataFrame(columns)


class StaticMuscleLoads:
    """Pose-dependent muscle loads for a static solve: load factor x the muscle loads of the
    current configuration (rest activation, zero velocity), evaluated in the load user functions
    and cached per configuration. :func:`solve_static_with_muscles` registers their dependence on
    the coordinates so that the static Newton Jacobian contains the muscle stiffness
    (``staticSolver.computeLoadsJacobian``; numerical differentiation by Exudyn).

    Exudyn differentiates each load by forward differences, one coordinate at a time
    (q_i + relativeEpsilon max(minimumCoordinateSize, |q_i|), the settings of
    :data:`DIFFERENTIATION`). The first configuration asked for that differs from the last
    unperturbed one in one coordinate starts a Jacobian: the loads of all its perturbed
    configurations are then evaluated in one batch (:meth:`Musculature._static_loads`) and served
    from the cache; a configuration outside the batch is evaluated alone (``single_evaluations``)."""

    def __init__(self, musculature: Musculature):
        self.musculature = musculature
        self.load_numbers: list[int] = []
        self._cache: dict[bytes, tuple] = {}
        self._last_key, self._last_value = None, None
        self._reader = None
        self._base = None  # the last configuration that was not a predicted perturbation
        self.single_evaluations = 0
        self.batched_evaluations = 0

    def _evaluate(self, coordinates: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """(forces, torques) per free body for configurations (K, n) of the ODE2 coordinates."""
        m = self.musculature
        r, R = self._reader.pose(coordinates)
        if m.controller is None:
            activation = np.broadcast_to(np.asarray(m.rest_activation, dtype=float), (len(m.names),))
        else:
            activation = np.array([m.controller.static_activation(m, pose) for pose in R])
        forces, torques = m._static_loads(r, R, activation)
        return list(zip(forces, torques))

    def _evaluate_perturbations(self, base: np.ndarray) -> None:
        """Cache the loads of every configuration Exudyn's forward differences perturb ``base`` to."""
        eps = DIFFERENTIATION.relativeEpsilon * np.maximum(DIFFERENTIATION.minimumCoordinateSize, np.abs(base))
        perturbed = np.tile(base, (len(base), 1))
        index = np.arange(len(base))
        perturbed[index, index] = base + eps
        for row, value in zip(perturbed, self._evaluate(perturbed)):
            self._cache[row.tobytes()] = value
        self.batched_evaluations += len(base)

    def loads(self, mbs) -> tuple[np.ndarray, np.ndarray]:
        """(forces, torques) per free body in the current configuration of ``mbs``."""
        coordinates = np.asarray(mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Current))
        key = coordinates.tobytes()
        if key == self._last_key:  # the loads of one configuration are asked for one after another
            return self._last_value
        value = self._cache.get(key)
        if value is None:
            if self._reader is None:  # the coordinate indices exist once the system is assembled
                self._reader = _RigidBodyStates(mbs, self._objects)
            if self._base is not None and np.count_nonzero(coordinates != self._base) == 1:
                self._evaluate_perturbations(self._base)
                value = self._cache.get(key)
            if value is None:  # a new unperturbed configuration (or an unforeseen perturbation)
                value = self._evaluate(coordinates[None])[0]
                self.single_evaluations += 1
                self._base = coordinates
                self._cache = {key: value}  # the perturbations of the previous one are done with
        self._last_key, self._last_value = key, value
        return value

    def attach(self, mbs, body_index, cg, keep_alive) -> None:
        m = self.musculature
        m.bind(list(body_index), cg)
        self._objects = [body_index[b] for b in m._free]
        slots = {b: i for i, b in enumerate(m._free)}

        for body in m.loaded_bodies:
            i = slots[body]

            def force(mbs_, factor, load_vector, i=i):
                return (factor * self.loads(mbs_)[0][i]).tolist()

            def torque(mbs_, factor, load_vector, i=i):
                return (factor * self.loads(mbs_)[1][i]).tolist()

            keep_alive.extend([force, torque])
            self.load_numbers.append(int(mbs.CreateForce(itemNumber=body_index[body], loadVector=[0.0, 0.0, 0.0],
                                                         bodyFixed=False, loadVectorUserFunction=force)))
            self.load_numbers.append(int(mbs.CreateTorque(itemNumber=body_index[body], loadVector=[0.0, 0.0, 0.0],
                                                          bodyFixed=False, loadVectorUserFunction=torque)))


@dataclass(frozen=True)
class _Differentiation:
    relativeEpsilon: float
    minimumCoordinateSize: float


#: Exudyn's numerical differentiation settings of the static Newton solver (its defaults, [-] and
#: [m or -]), set by :func:`solve_static_with_muscles` and predicted by :class:`StaticMuscleLoads`.
DIFFERENTIATION = _Differentiation(
    exu.SimulationSettings().staticSolver.newton.numericalDifferentiation.relativeEpsilon,
    exu.SimulationSettings().staticSolver.newton.numericalDifferentiation.minimumCoordinateSize)


def solve_static_with_muscles(built, static_loads: StaticMuscleLoads, load_steps: int = 10,
                              context: str = "muscle equilibrium", retries: int = 2,
                              initial_coordinates: np.ndarray | None = None) -> None:
    """Static solve of a model built with :class:`StaticMuscleLoads`: the settings of
    :func:`spine_model.mbs.simulate.run_static` (tolerances 1e-8 N / Nm, load ramp, retries with 4x
    more load steps from the unloaded state) plus the loads' Jacobian with respect to every ODE2
    coordinate. Leaves the solution in the system's current configuration. ``initial_coordinates``:
    the ODE2 coordinates Newton starts from (default the reference configuration)."""
    mbs = built.mbs
    coordinates = list(range(mbs.systemData.ODE2Size()))
    for load in static_loads.load_numbers:
        mbs.systemData.AddODE2LoadDependencies(load, coordinates)
    initial = (mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
               if initial_coordinates is None else list(initial_coordinates))
    error_text = ""
    for attempt in range(retries + 1):
        ss = static_settings(load_steps * 4 ** attempt)
        ss.staticSolver.computeLoadsJacobian = 1
        differentiation = ss.staticSolver.newton.numericalDifferentiation
        differentiation.relativeEpsilon = DIFFERENTIATION.relativeEpsilon
        differentiation.minimumCoordinateSize = DIFFERENTIATION.minimumCoordinateSize
        differentiation.addReferenceCoordinatesToEpsilon = False
        mbs.systemData.SetODE2Coordinates(initial, configuration=exu.ConfigurationType.Initial)
        try:
            if mbs.SolveStatic(ss) is not False:
                return
            error_text = "did not converge"
        except Exception as error:  # Exudyn raises SolverError when Newton fails at the minimum step
            error_text = str(error)
    raise SimulationError(f"{context}: the static solver failed with {load_steps}..{ss.staticSolver.numberOfLoadSteps} "
                          f"load steps: {error_text}")


@dataclass
class MuscleEquilibrium:
    coordinates: np.ndarray  # ODE2 position coordinates to start run_dynamic from
    positions: dict          # free-body CG positions [m] at the equilibrium
    rotations: dict          # rotation matrices (body -> global)
    loads: dict              # Musculature.body_loads at the equilibrium (rest activation, at rest)
    wall_seconds: float = np.nan
    # muscle-load evaluations of the static solve: 'single' (Newton iterates) and 'batched' (the
    # configurations of the finite-difference Jacobians, StaticMuscleLoads)
    load_evaluations: dict = dataclasses.field(default_factory=dict)


def _free_bodies(options: BuildOptions) -> list[str]:
    return [b for b in options.bodies if b != options.fixed_body or options.driven_base]


def equilibrate(model: ResolvedModel, musculature: Musculature, options: BuildOptions, load_steps: int = 10,
                context: str = "muscle equilibrium", initial_coordinates: np.ndarray | None = None) -> MuscleEquilibrium:
    """Static equilibrium at rest with the muscle loads (rest activation, zero velocity) included.

    ``options``: the BuildOptions of the dynamic run (bodies, fixed / driven base, gravity, static
    body loads as functions of the load factor); its base acceleration, base motion and
    musculature are ignored. Method: one static solve in which the muscle loads follow the
    configuration (:class:`StaticMuscleLoads`, their stiffness in the Newton Jacobian), ramped with
    the load factor. (A fixed-point iteration on frozen loads diverges here: the ligamentous neck
    is much softer in extension than the muscles' own stiffness: frozen loads at one pose move
    the head far beyond the next pose's loads.) Residual: the static Newton tolerance, 1e-8 N / Nm.
    """
    import time

    start = time.perf_counter()
    static = StaticMuscleLoads(musculature)
    built = build(model, dataclasses.replace(options, base_acceleration=None, base_motion=None, musculature=static))
    solve_static_with_muscles(built, static, load_steps, context=context, initial_coordinates=initial_coordinates)
    coordinates = static_coordinates(built)
    free = _free_bodies(options)
    out, cfg = exu.OutputVariableType, exu.ConfigurationType.Current
    positions = {b: np.asarray(built.mbs.GetObjectOutputBody(built.body_index[b], out.Position, [0.0, 0.0, 0.0], cfg))
                 for b in free}
    rotations = {b: np.reshape(built.mbs.GetObjectOutputBody(built.body_index[b], out.RotationMatrix, [0.0, 0.0, 0.0], cfg),
                               (3, 3)) for b in free}
    loads = musculature.body_loads(positions, rotations)
    return MuscleEquilibrium(coordinates, positions, rotations, loads, time.perf_counter() - start,
                             {"single": static.single_evaluations, "batched": static.batched_evaluations})


@dataclass
class NeckController:
    """Closed-loop neck-muscle control (the structure of the active human body models: Östh et al.
    2012 / 2015, Happee et al. 2017; shared/notes/literature.md): per muscle m

        u_m(t) = a_tonic,m + sum over (pitch, roll) of s_m d(t - tau)
                 + K_l max(0, L_m(t - tau) - L_m,0) / l_opt,m,
        d_pitch = K_p e + K_d de/dt - K_a a_x / g,   d_roll = K_p e + K_d de/dt + K_a a_y / g,

    clipped to [0, 1]. e = head pitch (flexion +) and roll (right bending +) in space relative to the
    upright reference (the vestibular / head-angle loop, head in space: the VCR type
    that Putra et al. 2022 recommend over head-on-torso), s_m = +1 for the muscles that oppose it
    (extensors for pitch, left benders for roll; :func:`tonic_activation`) and -1 for the others,
    so a flexing head drives the extensors and releases the flexors; a_x, a_y: the head CG's linear
    acceleration in the head frame (forward x, left y; without gravity, whose projection is the head
    angle already fed back), the otolith-type vestibular input: a deceleration (a_x < 0) throws the
    head into flexion, so it drives the extensors before the head has rotated, in proportion to the
    severity. It is sensed as the mean acceleration over :data:`ACCELERATION_WINDOW_S` (a velocity
    difference; the per-step difference of the implicit solver's velocities is noisy). The length
    loop (muscle spindles) drives every muscle stretched beyond its rest length. tau: the neural
    delay of all loops. a_tonic holds the head against gravity and contains the pre-impact
    co-contraction.

    No gain, delay or co-contraction level is available from the cited papers (their abstracts,
    in the literature notes, give none): every value is CALIBRATED on the NBDL 8 g mean input and
    validated on NBDL 15 g (``spine_model/model/data/nbdl_controller_calibration.csv``, scripts/calibrate_controller.py;
    the defaults of config ``nbdl.controller``, calibrated with the curved muscle paths of
    :mod:`spine_model.mbs.muscle_via` (config ``nbdl.curved_muscle_paths``): K_p 0.2639 /rad, K_d
    0.9745 s/rad, K_l 2.574 /l_opt, delay 10 ms (the lower bound of the searched 10-60 ms),
    co-contraction 0.05857, K_a 0 (the otolith-type loop is kept as an option but not supported
    by the 8 g data); objective the mean ISO/TS 18571 overall score of the six head channels,
    0.7742, i.e. a fit error of 0.226; docs/diagnosis_nbdl_controller.md). With the straight HYOID
    paths the best was K_p 0.5409, K_d 0.572, K_l 1.568, 10 ms, 0.02838 (0.7914), but in a
    buckled rest posture whose branch decided the fit more than the gains (same file); the curved
    paths remove that buckle.
    """

    head_angle_gain: float   # K_p [1/rad]
    head_rate_gain: float    # K_d [s/rad]
    length_gain: float       # K_l [1 / optimal fibre length]
    delay_s: float           # tau [s]
    co_contraction: float    # [-] target activation of every muscle in the tonic solve
    head_acceleration_gain: float = 0.0  # K_a [1/g] otolith-type head linear acceleration loop

    #: [s] window of the sensed head linear acceleration (velocity difference over it). ASSUMPTION: a
    #: smoothing choice, short against the 8 g / 15 g pulse rise (about 40 ms) and the delay.
    ACCELERATION_WINDOW_S = 0.005

    def __post_init__(self):
        for name in ("head_angle_gain", "head_rate_gain", "length_gain", "delay_s", "head_acceleration_gain"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"controller {name} must be >= 0, got {getattr(self, name)}")
        if not 0.0 <= self.co_contraction <= 1.0:
            raise ValueError(f"controller co_contraction must lie in [0, 1], got {self.co_contraction}")
        self.head_body = "C0"
        self.reference_angle = 0.0  # [rad] head pitch held: the upright reference posture (NBDL t = 0)
        self.reset()

    def static_activation(self, musculature: Musculature, R: np.ndarray) -> np.ndarray:
        """The activation at rest in pose R (slot rotation matrices): tonic plus the head-angle loop's
        steady state (at rest the rate and acceleration are 0 and the spindles sit at their rest
        length), so the static equilibrium under gravity is the one the controller holds before the pulse."""
        slot = musculature._free.index(self.head_body)
        pitch, roll = _pitch_roll(R[slot])
        tonic = np.broadcast_to(musculature.rest_activation, (len(musculature.names),))
        return np.clip(tonic + self.head_angle_gain * (musculature.extensor_sign * (pitch - self.reference_angle)
                                                       + musculature.lateral_sign * roll),
                       musculature.minimum_activation, 1.0)

    def reset(self) -> None:
        self._t: list[float] = []
        self._angle: list[tuple] = []  # (pitch, roll) [rad]
        self._rate: list[tuple] = []   # (pitch rate, roll rate) [rad/s]
        self._velocity: list[np.ndarray] = []  # head CG velocity in the head frame [m/s]
        self._length: list[np.ndarray] = []
        self._cursor = 0
        self._window_cursor = 0

    def record(self, musculature: Musculature, time_s: float, states, length: np.ndarray) -> None:
        """Store the sensed state of one update (head pitch and rate, head velocity, muscle lengths)."""
        _, R, v, w = states
        slot = musculature._free.index(self.head_body)
        if self._t and time_s <= self._t[-1]:
            return
        self._t.append(time_s)
        self._angle.append(_pitch_roll(R[slot]))
        self._rate.append((float(w[slot][1]), float(w[slot][0])))
        self._velocity.append(R[slot].T @ v[slot])
        self._length.append(length)

    def _index_at(self, time_s: float, cursor: int) -> int:
        """Index of the last record at or before ``time_s`` (0 before the first), advancing ``cursor``."""
        while cursor + 1 < len(self._t) and self._t[cursor + 1] <= time_s:
            cursor += 1
        return cursor

    def _head_acceleration(self, k: int, sensed: float) -> np.ndarray:
        """Head CG acceleration (head frame) [m/s^2] at record k: velocity difference over the window."""
        self._window_cursor = self._index_at(sensed - self.ACCELERATION_WINDOW_S, self._window_cursor)
        j = self._window_cursor
        if j >= k or self._t[j] > sensed - self.ACCELERATION_WINDOW_S:
            return np.zeros(3)
        return (self._velocity[k] - self._velocity[j]) / (self._t[k] - self._t[j])

    def excitation(self, musculature: Musculature, time_s: float) -> np.ndarray:
        """u (M,) at ``time_s`` from the states sensed ``delay_s`` earlier (the start state before)."""
        from spine_model import G_STANDARD

        tonic = np.broadcast_to(musculature.rest_activation, (len(musculature.names),))
        if not self._t:
            return np.asarray(tonic, dtype=float)
        sensed = time_s - self.delay_s
        self._cursor = self._index_at(sensed, self._cursor)
        k = self._cursor if self._t[self._cursor] <= sensed else 0
        (pitch, roll), (pitch_rate, roll_rate) = self._angle[k], self._rate[k]
        drive_pitch = self.head_angle_gain * (pitch - self.reference_angle) + self.head_rate_gain * pitch_rate
        drive_roll = self.head_angle_gain * roll + self.head_rate_gain * roll_rate
        if self.head_acceleration_gain > 0.0:
            accel = self._head_acceleration(k, sensed) / G_STANDARD
            drive_pitch -= self.head_acceleration_gain * accel[0]
            drive_roll += self.head_acceleration_gain * accel[1]
        stretch = np.maximum(self._length[k] - self._length[0], 0.0) / musculature._array_parameters.optimal_fibre_length
        u = (tonic + musculature.extensor_sign * drive_pitch + musculature.lateral_sign * drive_roll
             + self.length_gain * stretch)
        return np.clip(u, 0.0, 1.0)


def _pitch_roll(R: np.ndarray) -> tuple[float, float]:
    """(pitch about +y = flexion, roll about +x = right bending) [rad] of a body rotation matrix."""
    return float(np.arctan2(R[0, 2], R[0, 0])), float(np.arctan2(R[2, 1], R[2, 2]))
