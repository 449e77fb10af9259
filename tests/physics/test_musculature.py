"""Musculature (spine_model.mbs.musculature): the HYOID 1.2 muscle set as loads of the Exudyn model,
states 'passive' and 'active', the rest equilibrium with muscles, and the whiplash response.

Runs about 40 s: one rest equilibrium, three 50 ms rest runs, the 8.5 g case for 300 ms without and
with passive muscles, two 130 ms active runs (h = 0.1 ms and 0.05 ms).
"""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from spine_model.mbs.builder import BuildOptions, build
from spine_model.cases.whiplash import whiplash_metrics
from spine_model.laws.muscle import MuscleParameters, activation_derivative, muscle_force
from spine_model.laws.muscle_paths import (path_length_and_velocity, path_point_forces, path_point_velocities,
                                           path_points)
from spine_model.mbs.musculature import (ExcitationProfile, Musculature, _ArrayParameters, equilibrate,
                                         load_muscle_tables, tabulated_muscle_force)
from spine_model.model.parameters import BODIES, ModelParameterError
from spine_model.loading.pulses import triangular_pulse
from spine_model.mbs.simulate import SolverSettings, rotation_vector, run_dynamic, timeseries

FREE = [b for b in BODIES if b != "T1"]
PULSE = triangular_pulse(8.5, 105.0)
REST_DISPLACEMENT_MM = 0.05
REST_ROTATION_DEG = 0.05


def _rotation(vector) -> np.ndarray:
    """Rotation matrix of a rotation vector (Rodrigues)."""
    v = np.asarray(vector, dtype=float)
    angle = np.linalg.norm(v)
    if angle == 0.0:
        return np.eye(3)
    k = v / angle
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _random_state(model, bodies, seed):
    rng = np.random.default_rng(seed)
    cg = {b: model.body(b)["cg"] for b in BODIES}
    positions = {b: cg[b] + rng.normal(0.0, 0.003, 3) for b in bodies}
    rotations = {b: _rotation(rng.normal(0.0, 0.15, 3)) for b in bodies}
    velocities = {b: rng.normal(0.0, 0.5, 3) for b in bodies}
    angular = {b: rng.normal(0.0, 10.0, 3) for b in bodies}
    return positions, rotations, velocities, angular


def _max_rest_motion(run) -> tuple[float, float]:
    """Largest CG displacement [mm] and rotation [deg] of any free body from its initial pose."""
    displacement = rotation = 0.0
    for body, p in run["positions"].items():
        R = run["rotations"][body]
        displacement = max(displacement, 1e3 * np.linalg.norm(p - p[0], axis=1).max())
        rotation = max(rotation, max(np.degrees(np.linalg.norm(rotation_vector(R[0].T @ Ri))) for Ri in R))
    return displacement, rotation


def _run(model, musculature, settings, pulse=PULSE, initial=None):
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse,
                                      musculature=musculature))
    run = run_dynamic(built, settings, initial_coordinates=initial)
    series = timeseries(built, run, base_acceleration=pulse) if pulse is not None else None
    if musculature is not None and series is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    return run, series


# --------------------------------------------------------------------------------------------
# fixtures
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def rest(model):
    """Rest equilibrium with the muscles (the same for both states: same baseline excitation)."""
    musculature = Musculature(model, "passive")
    return equilibrate(model, musculature, BuildOptions(bodies=list(BODIES), fixed_body="T1"))


@pytest.fixture(scope="module")
def none_8g5(model):
    return _run(model, None, SolverSettings(end_time=0.3))[1]


@pytest.fixture(scope="module")
def passive_8g5(model, rest):
    musculature = Musculature(model, "passive")
    return _run(model, musculature, SolverSettings(end_time=0.3), initial=rest.coordinates)[1], musculature


@pytest.fixture(scope="module")
def active_130ms(model, rest):
    out = {}
    for h in (1e-4, 5e-5):
        musculature = Musculature(model, "active")
        out[h] = _run(model, musculature, SolverSettings(end_time=0.13, step_size=h), initial=rest.coordinates)[1]
    return out


# --------------------------------------------------------------------------------------------
# construction, excitation, force law
# --------------------------------------------------------------------------------------------
def test_states_and_excitation_profile(model):
    with pytest.raises(ValueError, match="'none' = no Musculature"):
        Musculature(model, "none")
    with pytest.raises(ValueError, match="coupling"):
        Musculature(model, "passive", coupling="implicit")
    with pytest.raises(ValueError):
        ExcitationProfile(level=1.5)
    with pytest.raises(ValueError):
        ExcitationProfile(latency_s=-0.01)
    p = ExcitationProfile(baseline=0.05, onset_s=0.01, latency_s=0.07, rise_time_s=0.02, level=0.6)
    assert p.excitation(0.2, "passive") == 0.05
    assert p.excitation(0.0, "active") == 0.05
    assert p.excitation(0.08, "active") == 0.05          # up to onset + latency
    assert p.excitation(0.09, "active") == pytest.approx(0.05 + 0.55 * 0.5)
    assert p.excitation(0.2, "active") == 0.6
    m = Musculature(model, "active", p)
    assert len(m.names) == 72                           # every included muscle of muscles.csv
    assert m.rest_activation == 0.05
    assert Musculature(model, "passive").rest_activation == 0.01  # u0 = 0 -> .osim minimum activation


def test_tabulated_force_and_damping_match_the_exact_law(model):
    muscles, _ = load_muscle_tables()
    params = [MuscleParameters(r.max_isometric_force_N, r.optimal_fibre_length_m, r.tendon_slack_length_m,
                               r.pennation_at_optimal_rad) for r in muscles.itertuples()]
    array = _ArrayParameters(params)
    rng = np.random.default_rng(3)
    rest_length = muscles["mtu_length_rest_m"].to_numpy()
    f_max = array.max_isometric_force
    for _ in range(20):
        length = rest_length * rng.uniform(0.7, 1.4, len(params))
        velocity = rng.normal(0.0, 0.3, len(params))
        activation = rng.uniform(0.0, 1.0, len(params))
        fast, damping = tabulated_muscle_force(length, velocity, activation, array, with_damping=True)
        exact = np.array([muscle_force(length[i], velocity[i], activation[i], p) for i, p in enumerate(params)])
        assert np.all(np.abs(fast - exact) <= 1e-6 * f_max)
        dv = 1e-5  # [m/s]; central difference of the exact law
        numeric = np.array([(muscle_force(length[i], velocity[i] + dv, activation[i], p)
                             - muscle_force(length[i], velocity[i] - dv, activation[i], p)) / (2 * dv)
                            for i, p in enumerate(params)])
        assert np.all(np.abs(damping - numeric) <= 1e-2 * np.abs(numeric) + 1e-3 * f_max)


def test_loads_match_muscle_paths_and_sum_to_zero_without_a_ground_fixed_body(model):
    """T1 driven (a free body): every muscle point is on a free body, so the muscle forces are
    internal: their sum and their moment sum about any point vanish."""
    musculature = Musculature(model, "active")
    cg = {b: model.body(b)["cg"] for b in BODIES}
    musculature.bind(list(BODIES), cg)
    positions, rotations, velocities, angular = _random_state(model, BODIES, seed=5)
    activation = np.random.default_rng(6).uniform(0.01, 1.0, len(musculature.names))
    loads = musculature.body_loads(positions, rotations, velocities, angular, activation)
    total_force = sum(loads["force"][b] for b in BODIES)
    total_moment = sum(loads["torque"][b] + np.cross(positions[b], loads["force"][b]) for b in BODIES)
    scale = sum(np.linalg.norm(loads["force"][b]) for b in BODIES)
    assert scale > 100.0
    assert np.linalg.norm(total_force) < 1e-12 * scale
    assert np.linalg.norm(total_moment) < 1e-12 * scale
    # the same loads muscle by muscle with spine_model.laws.muscle_paths and spine_model.laws.muscle
    muscles, paths = load_muscle_tables()
    force = {b: np.zeros(3) for b in BODIES}
    torque = {b: np.zeros(3) for b in BODIES}
    for m, row in enumerate(muscles.itertuples()):
        rows = paths[paths.muscle == row.name].sort_values("point_index")
        bodies = list(rows.body)
        local = rows[["x_m", "y_m", "z_m"]].to_numpy() - np.array([cg[b] for b in bodies])
        R = np.array([rotations[b] for b in bodies])
        points = path_points(local, np.array([positions[b] for b in bodies]), R)
        point_velocities = path_point_velocities(local, R, np.array([velocities[b] for b in bodies]),
                                                 np.array([angular[b] for b in bodies]))
        length, rate = path_length_and_velocity(points, point_velocities)
        tension = muscle_force(length, rate, activation[m], musculature.parameters[m])
        assert loads["tension"][m] == pytest.approx(tension, abs=1e-6 * row.max_isometric_force_N)
        for body, point, f in zip(bodies, points, path_point_forces(points, tension)):
            force[body] += f
            torque[body] += np.cross(point - positions[body], f)
    for b in BODIES:
        np.testing.assert_allclose(loads["force"][b], force[b], atol=1e-5 * scale)
        np.testing.assert_allclose(loads["torque"][b], torque[b], atol=1e-5 * scale)


def test_a_muscle_on_the_ground_fixed_body_contributes_nothing(model):
    muscles, paths = load_muscle_tables()
    ghost = muscles[muscles.name == "stern_mast"].assign(name="ground_only")
    ghost_paths = paths[paths.muscle == "stern_mast"].assign(muscle="ground_only", body="T1")
    table, points = pd.concat([muscles, ghost]), pd.concat([paths, ghost_paths])
    with_ghost = Musculature(model, "active", names=["stern_mast", "ground_only"], muscles=table, paths=points)
    without = Musculature(model, "active", names=["stern_mast"], muscles=table, paths=points)
    cg = {b: model.body(b)["cg"] for b in BODIES}
    for m in (with_ghost, without):
        m.bind(FREE, cg)
    positions, rotations, velocities, angular = _random_state(model, FREE, seed=7)
    a = with_ghost.body_loads(positions, rotations, velocities, angular, 0.5)
    b = without.body_loads(positions, rotations, velocities, angular, 0.5)
    assert a["tension"][1] > 0.0                      # it is taut, but all its points are on the ground
    for body in FREE:
        np.testing.assert_array_equal(a["force"][body], b["force"][body])
        np.testing.assert_array_equal(a["torque"][body], b["torque"][body])
    # in the Exudyn system: no extra load, no extra damper
    counts = []
    for m in (with_ghost, without):
        built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", musculature=m))
        counts.append((built.mbs.systemData.NumberOfLoads(), built.mbs.systemData.NumberOfObjects()))
    assert counts[0] == counts[1]


def test_points_on_bodies_outside_the_model_are_rejected(model):
    with pytest.raises(ModelParameterError, match="not in the model"):
        build(model, BuildOptions(bodies=["C3", "C4"], fixed_body="C4", musculature=Musculature(model, "passive")))


# --------------------------------------------------------------------------------------------
# rest equilibrium
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("state", ["passive", "active"])
def test_the_rest_equilibrium_stays_at_rest(model, rest, state):
    musculature = Musculature(model, state)
    assert musculature.rest_activation == 0.01
    run, _ = _run(model, musculature, SolverSettings(end_time=0.05), pulse=None, initial=rest.coordinates)
    displacement, rotation = _max_rest_motion(run)
    assert displacement < REST_DISPLACEMENT_MM and rotation < REST_ROTATION_DEG
    t, tension, activation = musculature.records()
    assert t[-1] == pytest.approx(0.05)
    np.testing.assert_allclose(tension, np.tile(rest.loads["tension"], (len(t), 1)), atol=1e-6)
    assert np.all(activation == 0.01)


def test_without_equilibration_the_upright_posture_moves(model):
    """The check above can fail: from the upright reference pose the muscles move the neck."""
    run, _ = _run(model, Musculature(model, "passive"), SolverSettings(end_time=0.05), pulse=None)
    displacement, rotation = _max_rest_motion(run)
    assert displacement > 10 * REST_DISPLACEMENT_MM and rotation > 10 * REST_ROTATION_DEG


def test_rest_equilibrium_pose_and_loads(model, rest):
    """At rest the muscles pull (passive fibre force plus minimum activation): the neck settles
    into a new pose under about 86 N of total tension; upright, their loads are unbalanced."""
    assert 50.0 < rest.loads["tension"].sum() < 150.0
    head = np.degrees(rotation_vector(rest.rotations["C0"]))
    assert abs(head[0]) < 1e-9 and abs(head[2]) < 1e-9  # sagittal
    assert abs(head[1]) > 1.0                           # the upright posture is not the rest pose


# --------------------------------------------------------------------------------------------
# whiplash 8.5 g
# --------------------------------------------------------------------------------------------
def test_sagittal_symmetry_with_muscles(passive_8g5, active_130ms):
    for series in (passive_8g5[0], active_130ms[1e-4]):
        assert series["head_y_mm"].abs().max() < 1e-3  # < 1e-6 m
        lateral = series.filter(regex="^(lateral_bending|axial_rotation)_").abs().to_numpy().max()
        # a sagittal load gives no lateral motion, to the solver's precision: the relative Newton
        # tolerance (1e-7, simulate.SolverSettings) times the ~100 deg sagittal response is 1e-5 deg;
        # a real asymmetry (a mirrored muscle or landmark off) gives degrees
        assert lateral < 1e-5


def test_passive_muscles_reduce_the_peak_head_extension(none_8g5, passive_8g5):
    series = passive_8g5[0]
    none = whiplash_metrics(none_8g5).set_index("metric")["value"]["peak_head_extension_deg"]
    passive = whiplash_metrics(series).set_index("metric")["value"]["peak_head_extension_deg"]
    head = series["head_rotation_deg"].to_numpy()
    assert passive < none - 5.0
    assert -(head - head[0]).min() < none - 5.0  # also measured from the rest pose (head starts extended)
    forces = series.filter(regex="^muscle_force_").to_numpy()
    assert forces.shape[1] == 72 and np.all(forces >= 0.0) and forces.sum(axis=1).max() > 300.0


def test_active_activation_follows_the_latency(active_130ms, passive_8g5):
    profile = ExcitationProfile()
    series = active_130ms[1e-4]
    t = series["time_ms"].to_numpy() * 1e-3
    activation = series.filter(regex="^muscle_activation_").to_numpy()
    assert activation.shape[1] == 72
    start = profile.onset_s + profile.latency_s
    before = t <= start + 1e-4  # one step: the first Euler step after the latency still uses u0
    assert np.all(activation[before] == 0.01)
    # u ramps from u0 = 0 and exceeds the minimum activation 0.01 after 0.01 / 0.2 * 30 ms = 1.5 ms
    assert np.all(activation[t > start + 0.002] > 0.01)
    assert np.all(activation[t > start + 0.02] > 0.05)
    after = activation[t > start + 0.002, 0]
    assert np.all(np.diff(after) > 0.0)  # rising while u > a
    # against a fine-step integration of the same ODE and excitation
    tau_act, tau_deact = MuscleParameters(1.0, 1.0, 1.0).activation_time_constant, MuscleParameters(1.0, 1.0, 1.0).deactivation_time_constant
    a, grid = 0.01, np.arange(0.0, 0.13 + 1e-9, 1e-6)
    reference = []
    for time in grid:
        reference.append(a)
        a += 1e-6 * activation_derivative(a, profile.excitation(time, "active"), tau_act, tau_deact, 0.01)
    np.testing.assert_allclose(activation[:, 0], np.interp(t, grid, reference), atol=2e-3)
    assert activation[-1, 0] > 0.15
    # identical to the passive run until the reflex starts
    passive = passive_8g5[0]
    early = t <= start
    np.testing.assert_allclose(series["head_rotation_deg"].to_numpy()[early],
                               passive["head_rotation_deg"].to_numpy()[:early.sum()], atol=1e-9)


def test_step_size_half_changes_little(active_130ms):
    """Explicit elastic muscle forces (one step lag) with semi-implicit damping: h = 0.1 ms and
    0.05 ms agree (the none case differs by 0.005 deg over 300 ms)."""
    a, b = active_130ms[1e-4], active_130ms[5e-5]
    assert (a["head_rotation_deg"] - b["head_rotation_deg"]).abs().max() < 0.1
    assert (a["head_x_mm"] - b["head_x_mm"]).abs().max() < 0.2
    forces = [c for c in a.columns if c.startswith("muscle_force_")]
    assert (a[forces] - b[forces]).abs().to_numpy().max() < 2.0
