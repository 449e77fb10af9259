"""Hill-type muscle element: small pure functions, SI units.

Formulation: the Millard2012EquilibriumMuscle of OpenSim (Millard M, Uchida T, Seth A, Delp SL
(2013) "Flexing computational muscle: modeling and simulation of musculotendon dynamics",
J Biomech Eng 135(2):021005), i.e. the formulation to which the muscle parameters of the OpenSim
HYOID 1.2 neck model (Mortensen, Vasavada & Merryweather 2018, PLoS ONE 13(6):e0199912;
``shared/reference_sources/opensim_HYOID_Mortensen2018_neck/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim``,
"the .osim" below) belong. All 72 muscles of that model use identical curve parameters.

* Activation: first-order, activation-dependent time constant (Thelen DG (2003) J Biomech Eng
  125:70-77, eqs 1-2, after Winters 1995; the form of OpenSim's Millard2012EquilibriumMuscle):
  da/dt = (u - a) / tau, tau = tau_act (0.5 + 1.5 a) if u > a, else tau_deact / (0.5 + 1.5 a).
* Active force-length, passive (fibre) force-length and force-velocity: the C2-continuous
  piecewise quintic Bezier curves of Millard et al. 2013, built from the curve parameters the
  .osim states (ActiveForceLengthCurve, ForceVelocityCurve) or the OpenSim defaults where the
  .osim says "All properties of this object have their default values" (FiberForceLengthCurve).
  The curves are evaluated exactly (Bezier parameter found by safeguarded Newton iteration), no
  closed-form fit. The construction (corner control points, curviness scaling 0.1 + 0.8 c,
  shoulder half-width 0.05, knot positions) follows OpenSim 4's SmoothSegmentedFunctionFactory;
  it is written from that definition, not checked numerically against an OpenSim installation.
* Pennation: constant-thickness (constant-height) model, l_M sin(alpha) = l_opt sin(alpha_opt).
* Tendon: RIGID (l_T = tendon slack length). Acceptable when the tendon is short against the
  fibres: with the .osim's default TendonForceLengthCurve the tendon strain at max isometric force
  is 0.049, so a rigid tendon misplaces the fibre by at most about 0.049 * l_Ts / l_opt optimal
  fibre lengths at full force. In HYOID 1.2, l_Ts / l_opt is 0.14-2.72 (median 0.66; 52 of 72
  muscles < 1; > 2 only for the stylohyoids), i.e. <= 5 % of l_opt for the < 1 muscles and
  <= 13 % for the stylohyoids. Note the .osim itself simulates compliant tendons
  (ignore_tendon_compliance false); the rigid tendon is this model's simplification.
* Sign conventions: fibre / MTU velocity positive when lengthening, negative when shortening;
  normalised velocity = fibre velocity / (max_contraction_velocity * optimal_fibre_length), so -1
  is maximal shortening. Forces are tensile-positive and never negative.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# ---------------------------------------------------------------------------------------------
# Constants of the curves, as stated in the .osim (line numbers: first muscle, digastric_post).
# ---------------------------------------------------------------------------------------------
# ActiveForceLengthCurve (.osim lines 2491-2499), identical for all 72 muscles.
AFL_MIN_NORM_ACTIVE_FIBRE_LENGTH = 0.4441   # [-] start of steep ascending limb (l. 2491)
AFL_TRANSITION_NORM_FIBRE_LENGTH = 0.73     # [-] steep -> shallow ascending limb (l. 2493)
AFL_MAX_NORM_ACTIVE_FIBRE_LENGTH = 1.8123   # [-] end of descending limb (l. 2495)
AFL_SHALLOW_ASCENDING_SLOPE = 0.8616        # [-] slope of the shallow ascending limb (l. 2497)
AFL_MINIMUM_VALUE = 0.0                     # [-] curve value outside the active range (l. 2499)
AFL_CURVINESS = 1.0                         # [-] fixed in OpenSim's ActiveForceLengthCurve (not a property)

# ForceVelocityCurve (.osim lines 2504-2518).
FV_CONCENTRIC_SLOPE_AT_VMAX = 0.0           # [-] slope at v = -1 (l. 2504)
FV_CONCENTRIC_SLOPE_NEAR_VMAX = 0.25        # [-] slope at v = -0.9 (l. 2506)
FV_ISOMETRIC_SLOPE = 5.0                    # [-] slope at v = 0 (l. 2508)
FV_ECCENTRIC_SLOPE_AT_VMAX = 0.0            # [-] slope at v = +1 (l. 2510)
FV_ECCENTRIC_SLOPE_NEAR_VMAX = 0.15         # [-] slope at v = +0.9 (l. 2512)
FV_MAX_ECCENTRIC_MULTIPLIER = 1.4           # [-] value at v = +1 (eccentric plateau) (l. 2514)
FV_CONCENTRIC_CURVINESS = 0.6               # [-] (l. 2516)
FV_ECCENTRIC_CURVINESS = 0.9                # [-] (l. 2518)

# FiberForceLengthCurve: "All properties of this object have their default values" (l. 2521-2523);
# OpenSim defaults (Millard et al. 2013 passive-fibre curve). UNVERIFIED: the default values below are
# recalled from the OpenSim 4 source, not read from a file here; check them before relying on them.
FPE_STRAIN_AT_ZERO_FORCE = 0.0              # [-] fibre strain where passive force starts
FPE_STRAIN_AT_ONE_NORM_FORCE = 0.7          # [-] fibre strain where passive force = max isometric force
FPE_STIFFNESS_AT_LOW_FORCE = 0.2            # [-] normalised stiffness at the foot of the curve
FPE_STIFFNESS_AT_ONE_NORM_FORCE = 2.0 / (FPE_STRAIN_AT_ONE_NORM_FORCE - FPE_STRAIN_AT_ZERO_FORCE)  # [-]
FPE_CURVINESS = 0.75                        # [-]

# TendonForceLengthCurve: defaults (l. 2525-2527); used here only to bound the rigid-tendon error.
TENDON_STRAIN_AT_ONE_NORM_FORCE = 0.049     # [-] OpenSim default strain_at_one_norm_force (recalled, unverified)


# ---------------------------------------------------------------------------------------------
# Parameters of one muscle.
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class MuscleParameters:
    """Parameters of one Hill-type muscle (one Millard2012EquilibriumMuscle entry of the .osim).

    ``max_contraction_velocity``, ``activation_time_constant`` and ``deactivation_time_constant``
    are absent from every muscle of the .osim, so OpenSim applies its defaults; the defaults here
    are those OpenSim 4 defaults (Muscle: 10 optimal fibre lengths/s; Millard2012EquilibriumMuscle:
    0.010 s, 0.040 s).
    """

    max_isometric_force: float                # [N]   .osim <max_isometric_force>
    optimal_fibre_length: float               # [m]   .osim <optimal_fiber_length>
    tendon_slack_length: float                # [m]   .osim <tendon_slack_length>
    pennation_at_optimal: float = 0.0         # [rad] .osim <pennation_angle_at_optimal>
    max_contraction_velocity: float = 10.0    # [optimal fibre lengths / s] OpenSim default (recalled, unverified)
    activation_time_constant: float = 0.010   # [s]   OpenSim default (recalled, unverified)
    deactivation_time_constant: float = 0.040  # [s]  OpenSim default (recalled, unverified)
    minimum_activation: float = 0.01          # [-]   .osim <minimum_activation> (l. 2487)
    fibre_damping: float = 0.0                # [-]   normalised fibre damping beta (0: undamped model)

    @property
    def fibre_thickness(self) -> float:
        """Constant height l_opt sin(alpha_opt) [m] of the pennate fibre (constant-thickness model)."""
        return self.optimal_fibre_length * float(np.sin(self.pennation_at_optimal))

    @property
    def tendon_to_fibre_ratio(self) -> float:
        """Tendon slack length / optimal fibre length [-] (rigid-tendon adequacy, see module doc)."""
        return self.tendon_slack_length / self.optimal_fibre_length


# ---------------------------------------------------------------------------------------------
# Activation dynamics.
# ---------------------------------------------------------------------------------------------
def activation_derivative(activation, excitation, tau_act: float, tau_deact: float,
                          minimum_activation: float = 0.0):
    """da/dt [1/s] of first-order activation dynamics (Thelen 2003, eqs 1-2; OpenSim Millard2012).

    da/dt = (u - a) / tau with tau = tau_act (0.5 + 1.5 a) when u > a (activation) and
    tau = tau_deact / (0.5 + 1.5 a) otherwise (deactivation). a and u are clamped to
    [minimum_activation, 1] first, as OpenSim does. Because tau depends on a, the 63 % rise time
    from a = 0 to u = 1 is 1.052 tau_act and the 63 % decay time from 1 to 0 is 0.715 tau_deact
    (closed-form integrals of the law, checked in the tests).

    tau_act, tau_deact [s]; activation, excitation [-] (scalars or arrays).
    """
    a = np.clip(np.asarray(activation, dtype=float), minimum_activation, 1.0)
    u = np.clip(np.asarray(excitation, dtype=float), minimum_activation, 1.0)
    tau = np.where(u > a, tau_act * (0.5 + 1.5 * a), tau_deact / (0.5 + 1.5 * a))
    out = (u - a) / tau
    return float(out) if out.ndim == 0 else out


# ---------------------------------------------------------------------------------------------
# Quintic Bezier curves (Millard et al. 2013; OpenSim SmoothSegmentedFunctionFactory).
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BezierCurve:
    """A piecewise quintic Bezier curve y(x), linearly extrapolated outside [x_min, x_max].

    x_ctrl, y_ctrl: (n_segments, 6) control points; x_min/x_max: domain; y/slope at the ends.
    """

    x_ctrl: np.ndarray
    y_ctrl: np.ndarray
    y_left: float
    slope_left: float
    y_right: float
    slope_right: float

    @property
    def x_min(self) -> float:
        return float(self.x_ctrl[0, 0])

    @property
    def x_max(self) -> float:
        return float(self.x_ctrl[-1, -1])


def scale_curviness(curviness: float) -> float:
    """OpenSim's map of a user curviness c in [0, 1] to the control-point fraction 0.1 + 0.8 c."""
    return 0.1 + 0.8 * curviness


def corner_control_points(x0, y0, dydx0, x1, y1, dydx1, curviness):
    """Six control points of one quintic Bezier 'elbow' from (x0, y0, dydx0) to (x1, y1, dydx1).

    The tangent lines at the two ends intersect at C; the inner control points are pulled towards C
    by the (scaled) curviness: P1 = P2 = P0 + c (C - P0), P3 = P4 = P5 + c (C - P5).
    Returns (x[6], y[6]).
    """
    if abs(dydx0 - dydx1) > np.sqrt(np.finfo(float).eps):
        xc = (y1 - y0 - x1 * dydx1 + x0 * dydx0) / (dydx0 - dydx1)
    else:
        xc = 0.5 * (x0 + x1)
    yc = (xc - x1) * dydx1 + y1
    tol = 1e-6
    if not (min(x0, x1) - tol <= xc <= max(x0, x1) + tol):
        raise ValueError("corner intersection lies outside the segment: inconsistent curve parameters")
    p1 = (x0 + curviness * (xc - x0), y0 + curviness * (yc - y0))
    p3 = (x1 + curviness * (xc - x1), y1 + curviness * (yc - y1))
    return (np.array([x0, p1[0], p1[0], p3[0], p3[0], x1]),
            np.array([y0, p1[1], p1[1], p3[1], p3[1], y1]))


def _curve(segments, y_left, slope_left, y_right, slope_right) -> BezierCurve:
    return BezierCurve(np.array([s[0] for s in segments]), np.array([s[1] for s in segments]),
                       y_left, slope_left, y_right, slope_right)


def active_force_length_curve(x0: float, x1: float, x3: float, shallow_slope: float,
                              minimum_value: float, curviness: float = AFL_CURVINESS) -> BezierCurve:
    """Millard 2013 active force-length curve: 5 Bezier elbows, peak 1 at l~ = 1 (x2).

    x0: min normalised active length; x1: transition length; x3: max normalised active length;
    shallow_slope: slope of the shallow ascending limb; minimum_value: value outside [x0, x3].
    """
    c = scale_curviness(curviness)
    x2 = 1.0
    x_delta = 0.05 * x2                 # half width of the plateau "shoulder"
    xs = x2 - x_delta
    y0, dydx0 = 0.0, 0.0
    y1 = 1.0 - shallow_slope * (xs - x1)
    dydx01 = 1.25 * (y1 - y0) / (x1 - x0)
    x01, y01 = x0 + 0.5 * (x1 - x0), y0 + 0.5 * (y1 - y0)
    x1s, y1s = x1 + 0.5 * (xs - x1), y1 + 0.5 * (1.0 - y1)
    y2, dydx2 = 1.0, 0.0
    y3, dydx3 = 0.0, 0.0
    x23 = (x2 + x_delta) + 0.5 * (x3 - (x2 + x_delta))
    y23 = y2 + 0.5 * (y3 - y2)
    dydx23 = (y3 - y2) / ((x3 - x_delta) - (x2 + x_delta))
    segments = [
        corner_control_points(x0, minimum_value, dydx0, x01, y01, dydx01, c),
        corner_control_points(x01, y01, dydx01, x1s, y1s, shallow_slope, c),
        corner_control_points(x1s, y1s, shallow_slope, x2, y2, dydx2, c),
        corner_control_points(x2, y2, dydx2, x23, y23, dydx23, c),
        corner_control_points(x23, y23, dydx23, x3, minimum_value, dydx3, c),
    ]
    return _curve(segments, minimum_value, 0.0, minimum_value, 0.0)


def fibre_force_length_curve(strain_at_zero_force: float, strain_at_one_norm_force: float,
                             stiffness_at_low_force: float, stiffness_at_one_norm_force: float,
                             curviness: float) -> BezierCurve:
    """Millard 2013 passive fibre force-length curve: 2 Bezier elbows, 0 below slack, linear beyond 1."""
    c = scale_curviness(curviness)
    x_zero, y_zero = 1.0 + strain_at_zero_force, 0.0
    x_iso, y_iso = 1.0 + strain_at_one_norm_force, 1.0
    delta_x = min(0.1 / stiffness_at_one_norm_force, 0.1 * (x_iso - x_zero))
    x_low = x_zero + delta_x
    x_foot = x_zero + 0.5 * (x_low - x_zero)
    y_low = stiffness_at_low_force * (x_low - x_foot)
    segments = [
        corner_control_points(x_zero, y_zero, 0.0, x_low, y_low, stiffness_at_low_force, c),
        corner_control_points(x_low, y_low, stiffness_at_low_force, x_iso, y_iso,
                              stiffness_at_one_norm_force, c),
    ]
    return _curve(segments, 0.0, 0.0, y_iso, stiffness_at_one_norm_force)


def force_velocity_curve(slope_conc_vmax: float, slope_conc_near_vmax: float, slope_iso: float,
                         slope_ecc_vmax: float, slope_ecc_near_vmax: float, max_ecc_multiplier: float,
                         conc_curviness: float, ecc_curviness: float) -> BezierCurve:
    """Millard 2013 force-velocity curve on v~ in [-1, 1]: 0 at -1, 1 at 0, max_ecc_multiplier at +1."""
    cc, ce = scale_curviness(conc_curviness), scale_curviness(ecc_curviness)
    xc, yc = -1.0, 0.0
    x_near_c = -0.9
    y_near_c = yc + 0.5 * slope_conc_near_vmax * (x_near_c - xc) + 0.5 * slope_conc_vmax * (x_near_c - xc)
    xe, ye = 1.0, max_ecc_multiplier
    x_near_e = 0.9
    y_near_e = ye + 0.5 * slope_ecc_near_vmax * (x_near_e - xe) + 0.5 * slope_ecc_vmax * (x_near_e - xe)
    segments = [
        corner_control_points(xc, yc, slope_conc_vmax, x_near_c, y_near_c, slope_conc_near_vmax, cc),
        corner_control_points(x_near_c, y_near_c, slope_conc_near_vmax, 0.0, 1.0, slope_iso, cc),
        corner_control_points(0.0, 1.0, slope_iso, x_near_e, y_near_e, slope_ecc_near_vmax, ce),
        corner_control_points(x_near_e, y_near_e, slope_ecc_near_vmax, xe, ye, slope_ecc_vmax, ce),
    ]
    return _curve(segments, yc, slope_conc_vmax, ye, slope_ecc_vmax)


_BINOMIAL5 = np.array([1.0, 5.0, 10.0, 10.0, 5.0, 1.0])


def _bezier(ctrl: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Quintic Bezier value for per-point control rows ctrl (n, 6) at parameters u (n,)."""
    k = np.arange(6)
    basis = _BINOMIAL5 * u[:, None] ** k * (1.0 - u[:, None]) ** (5 - k)
    return np.sum(basis * ctrl, axis=1)


def _bezier_derivative(ctrl: np.ndarray, u: np.ndarray) -> np.ndarray:
    """d/du of the quintic Bezier (a quartic Bezier of 5 (P_{i+1} - P_i))."""
    k = np.arange(5)
    binom4 = np.array([1.0, 4.0, 6.0, 4.0, 1.0])
    basis = binom4 * u[:, None] ** k * (1.0 - u[:, None]) ** (4 - k)
    return 5.0 * np.sum(basis * np.diff(ctrl, axis=1), axis=1)


#: Parameters per segment at which x(u) is sampled for the first Newton guess of evaluate_curve.
_GUESS_SAMPLES = 129


def _segment_parameters(x_ctrl: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """First guess and bracket (u, lo, hi) of the Bezier parameter with x(u) = xi, for points xi
    inside one segment with control x values ``x_ctrl`` (6,): x(u) is sampled at
    :data:`_GUESS_SAMPLES` parameters (monotone: the control x values are) and interpolated."""
    grid = np.linspace(0.0, 1.0, _GUESS_SAMPLES)
    sampled = _bezier(np.broadcast_to(x_ctrl, (_GUESS_SAMPLES, 6)), grid)
    upper = np.clip(np.searchsorted(sampled, xi, side="right"), 1, _GUESS_SAMPLES - 1)
    return np.interp(xi, sampled, grid), grid[upper - 1], grid[upper]


def evaluate_curve(curve: BezierCurve, x):
    """y(x) of a piecewise quintic Bezier curve (scalar or array), linear outside its domain.

    Within a segment x(u) is monotone (its control x are), so u is found by Newton iteration
    safeguarded by bisection to |x(u) - x| < 1e-13, then y = y(u). Array path: Newton starts from
    x(u) sampled per segment and stops for each point once it meets the tolerance.
    """
    if isinstance(x, (float, int)):
        return _evaluate_scalar(curve, float(x))
    xa = np.asarray(x, dtype=float)
    flat = np.atleast_1d(xa).ravel()
    y = np.empty_like(flat)
    left = flat < curve.x_min
    right = flat > curve.x_max
    inside = ~(left | right)
    y[left] = curve.y_left + curve.slope_left * (flat[left] - curve.x_min)
    y[right] = curve.y_right + curve.slope_right * (flat[right] - curve.x_max)
    if np.any(inside):
        xi = flat[inside]
        starts = curve.x_ctrl[:, 0]
        seg = np.clip(np.searchsorted(starts, xi, side="right") - 1, 0, len(starts) - 1)
        xc, yc = curve.x_ctrl[seg], curve.y_ctrl[seg]
        u, lo, hi = np.empty_like(xi), np.empty_like(xi), np.empty_like(xi)
        for k in np.unique(seg):
            mask = seg == k
            u[mask], lo[mask], hi[mask] = _segment_parameters(curve.x_ctrl[k], xi[mask])
        active = np.arange(len(xi))  # points still above the tolerance
        for _ in range(60):
            ua, xca = u[active], xc[active]
            f = _bezier(xca, ua) - xi[active]
            open_ = np.abs(f) >= 1e-13
            if not np.any(open_):
                break
            active, ua, xca, f = active[open_], ua[open_], xca[open_], f[open_]
            lo[active] = np.where(f < 0.0, ua, lo[active])
            hi[active] = np.where(f > 0.0, ua, hi[active])
            df = _bezier_derivative(xca, ua)
            with np.errstate(divide="ignore", invalid="ignore"):
                step = ua - f / df
            bad = ~np.isfinite(step) | (step <= lo[active]) | (step >= hi[active])
            u[active] = np.where(bad, 0.5 * (lo[active] + hi[active]), step)
        y[inside] = _bezier(yc, u)
    if xa.ndim == 0:
        return float(y[0])
    return y.reshape(xa.shape)


def _evaluate_scalar(curve: BezierCurve, x: float) -> float:
    """Pure-Python path of :func:`evaluate_curve` for one float (same algorithm, ~20x faster)."""
    if x < curve.x_min:
        return curve.y_left + curve.slope_left * (x - curve.x_min)
    if x > curve.x_max:
        return curve.y_right + curve.slope_right * (x - curve.x_max)
    starts = curve.x_ctrl[:, 0]
    seg = max(0, min(int(np.searchsorted(starts, x, side="right")) - 1, len(starts) - 1))
    px = [float(v) for v in curve.x_ctrl[seg]]
    py = [float(v) for v in curve.y_ctrl[seg]]
    binom = (1.0, 5.0, 10.0, 10.0, 5.0, 1.0)

    def value(p, u):
        w = 1.0 - u
        return sum(binom[k] * u ** k * w ** (5 - k) * p[k] for k in range(6))

    lo, hi = 0.0, 1.0
    u = min(1.0, max(0.0, (x - px[0]) / (px[5] - px[0])))
    for _ in range(60):
        f = value(px, u) - x
        if abs(f) < 1e-13:
            break
        if f < 0.0:
            lo = u
        else:
            hi = u
        w = 1.0 - u
        df = 5.0 * sum((1.0, 4.0, 6.0, 4.0, 1.0)[k] * u ** k * w ** (4 - k) * (px[k + 1] - px[k])
                       for k in range(5))
        step = u - f / df if df != 0.0 else lo - 1.0
        u = step if lo < step < hi else 0.5 * (lo + hi)
    return value(py, u)


ACTIVE_FORCE_LENGTH_CURVE = active_force_length_curve(
    AFL_MIN_NORM_ACTIVE_FIBRE_LENGTH, AFL_TRANSITION_NORM_FIBRE_LENGTH,
    AFL_MAX_NORM_ACTIVE_FIBRE_LENGTH, AFL_SHALLOW_ASCENDING_SLOPE, AFL_MINIMUM_VALUE)
FIBRE_FORCE_LENGTH_CURVE = fibre_force_length_curve(
    FPE_STRAIN_AT_ZERO_FORCE, FPE_STRAIN_AT_ONE_NORM_FORCE, FPE_STIFFNESS_AT_LOW_FORCE,
    FPE_STIFFNESS_AT_ONE_NORM_FORCE, FPE_CURVINESS)
FORCE_VELOCITY_CURVE = force_velocity_curve(
    FV_CONCENTRIC_SLOPE_AT_VMAX, FV_CONCENTRIC_SLOPE_NEAR_VMAX, FV_ISOMETRIC_SLOPE,
    FV_ECCENTRIC_SLOPE_AT_VMAX, FV_ECCENTRIC_SLOPE_NEAR_VMAX, FV_MAX_ECCENTRIC_MULTIPLIER,
    FV_CONCENTRIC_CURVINESS, FV_ECCENTRIC_CURVINESS)


def active_force_length(normalised_length):
    """Active force-length multiplier f_L [-] at fibre length / optimal fibre length [-].

    1 at 1.0 (optimal); 0 at and outside [0.4441, 1.8123] (the .osim's ActiveForceLengthCurve);
    asymmetric: steep then shallow ascending limb, longer descending limb.
    """
    return evaluate_curve(ACTIVE_FORCE_LENGTH_CURVE, normalised_length)


def passive_force_length(normalised_length):
    """Passive fibre force-length multiplier f_PE [-] at fibre length / optimal fibre length [-].

    0 at and below 1.0 (slack at the optimal length: strain_at_zero_force 0), 1 at 1.7
    (strain_at_one_norm_force 0.7), linear with slope 2/0.7 beyond; monotone non-decreasing.
    """
    return evaluate_curve(FIBRE_FORCE_LENGTH_CURVE, normalised_length)


def force_velocity(normalised_velocity):
    """Force-velocity multiplier f_V [-] at fibre velocity / (v_max l_opt) [-], lengthening positive.

    0 at -1 (maximal shortening) and below; 1 at 0 (isometric, slope 5); rises to the eccentric
    plateau 1.4 at +1 and stays there beyond.
    """
    return evaluate_curve(FORCE_VELOCITY_CURVE, normalised_velocity)


# ---------------------------------------------------------------------------------------------
# Pennation and the musculotendon unit with a rigid tendon.
# ---------------------------------------------------------------------------------------------
def pennation_angle(fibre_length, optimal_length: float, pennation_at_optimal: float):
    """Pennation angle alpha [rad] of a constant-thickness pennate muscle.

    l_M sin(alpha) = l_opt sin(alpha_opt) (constant height), so alpha grows as the fibre shortens
    and reaches pi/2 when l_M equals the height. fibre_length, optimal_length [m] (> 0).
    """
    lm = np.asarray(fibre_length, dtype=float)
    s = np.clip(optimal_length * np.sin(pennation_at_optimal) / lm, -1.0, 1.0)
    out = np.arcsin(s)
    return float(out) if out.ndim == 0 else out


def rigid_tendon_fibre_kinematics(mtu_length, mtu_velocity, params: MuscleParameters):
    """Fibre length [m], fibre velocity [m/s] and pennation [rad] of a rigid-tendon MTU.

    The fibre's projection on the line of action is l_MTU - l_Ts, its height is constant:
    l_M = sqrt((l_MTU - l_Ts)^2 + h^2), v_M = v_MTU cos(alpha). Only meaningful while
    l_MTU > l_Ts (a shorter MTU has a slack tendon; :func:`muscle_force` returns 0 there).
    """
    along = np.asarray(mtu_length, dtype=float) - params.tendon_slack_length
    h = params.fibre_thickness
    lm = np.sqrt(along * along + h * h)
    with np.errstate(divide="ignore", invalid="ignore"):
        cos_a = np.where(lm > 0.0, along / np.where(lm > 0.0, lm, 1.0), 0.0)
    alpha = np.arccos(np.clip(cos_a, -1.0, 1.0))
    vm = np.asarray(mtu_velocity, dtype=float) * cos_a
    return lm, vm, alpha


def fibre_force_normalised(normalised_length, normalised_velocity, activation, fibre_damping=0.0):
    """Fibre force / max isometric force [-]: a f_L(l~) f_V(v~) + f_PE(l~) + beta v~ (Millard 2013)."""
    return (np.asarray(activation, dtype=float) * np.asarray(active_force_length(normalised_length))
            * np.asarray(force_velocity(normalised_velocity))
            + np.asarray(passive_force_length(normalised_length))
            + fibre_damping * np.asarray(normalised_velocity, dtype=float))


def muscle_force(mtu_length, mtu_velocity, activation, params: MuscleParameters):
    """Tensile force [N] along the line of action of a rigid-tendon Hill-type MTU (never negative).

    F = F_max (a f_L(l~) f_V(v~) + f_PE(l~) + beta v~) cos(alpha), l~ = l_M / l_opt,
    v~ = v_M / (v_max l_opt), with the fibre kinematics of :func:`rigid_tendon_fibre_kinematics`.
    Zero while l_MTU <= l_Ts (slack tendon). mtu_length [m]; mtu_velocity [m/s], lengthening
    positive; activation [-] clipped to [0, 1]. Scalars or broadcastable arrays.
    """
    length = np.asarray(mtu_length, dtype=float)
    velocity = np.asarray(mtu_velocity, dtype=float)
    a = np.clip(np.asarray(activation, dtype=float), 0.0, 1.0)
    length, velocity, a = np.broadcast_arrays(length, velocity, a)
    lm, vm, alpha = rigid_tendon_fibre_kinematics(length, velocity, params)
    l_norm = lm / params.optimal_fibre_length
    v_norm = vm / (params.max_contraction_velocity * params.optimal_fibre_length)
    fibre = fibre_force_normalised(l_norm, v_norm, a, params.fibre_damping)
    force = params.max_isometric_force * fibre * np.cos(alpha)
    force = np.where(length > params.tendon_slack_length, np.maximum(force, 0.0), 0.0)
    return float(force) if force.ndim == 0 else force
