"""Physics of the assembled model: rest, symmetry, base motion, load signs, divergence."""
import numpy as np
import pandas as pd
import pytest

from spine_model.mbs.builder import BuildOptions, build
from spine_model.cases.whiplash import run_whiplash
from spine_model.cases.segment import segment_response
from spine_model.loading.pulses import Pulse
from spine_model.mbs.simulate import SimulationError, SolverSettings, run_dynamic

SHORT = SolverSettings(end_time=0.05, step_size=2e-4, output_period=1e-3)


def test_model_at_rest_stays_at_rest(model):
    zero = Pulse(np.array([0.0, 1.0]), np.array([0.0, 0.0]), "zero")
    series, _, _ = run_whiplash(model, zero, SHORT, case="rest")
    motion = series.drop(columns=["time_ms", "t1_accel_g"]).filter(regex="rotation|bending|head_")
    assert motion.abs().to_numpy().max() < 1e-6
    forces = series.filter(like="disc_axial_")
    assert forces.abs().to_numpy().max() < 1e-6  # unloaded at rest: no prestress
    assert series.filter(like="ligament_ratio_").to_numpy().max() < 1e-9


def test_sagittal_pulse_gives_no_lateral_or_axial_motion(whiplash_8g5):
    series, _, _ = whiplash_8g5
    assert series["head_x_mm"].abs().max() > 10  # there is motion ...
    assert series["head_y_mm"].abs().max() < 1e-3  # ... but none out of the sagittal plane
    out_of_plane = series.filter(regex="^(lateral_bending|axial_rotation)_|head_lateral|head_axial")
    assert out_of_plane.abs().to_numpy().max() < 1e-3
    left = series.filter(regex="ligament_ratio_JC_left").to_numpy()
    right = series.filter(regex="ligament_ratio_JC_right").to_numpy()
    assert np.allclose(left, right, atol=1e-6)


def test_base_acceleration_is_applied(model):
    """A body on a disc under a steady base acceleration a: disc shear force = m a (d'Alembert)."""
    accel = 9.81
    ramp = Pulse(np.array([0.0, 0.02, 10.0]), np.array([0.0, accel, accel]), "ramp")
    built = build(model, BuildOptions(bodies=["C3", "C4"], fixed_body="C4", base_acceleration=ramp,
                                      ligaments=False))
    run = run_dynamic(built, SolverSettings(end_time=0.4, step_size=5e-4, output_period=5e-3))
    mass = model.body("C3")["mass"]
    shear = run["connector_forces"]["C3-C4"][-1, 0]
    # the disc resists the inertial load -m a: its force on C3 is +m a, i.e. connector force -m a
    assert shear == pytest.approx(-mass * accel, rel=0.02)


def test_disc_axial_force_sign_is_tension_positive(model):
    tension = segment_response(model, "C3-C4", "tension", 73.6, 1.8, load_steps=2)
    compression = segment_response(model, "C3-C4", "compression", 73.6, 1.8, load_steps=2)
    assert tension["translation_z_mm"].iloc[-1] > 0 > compression["translation_z_mm"].iloc[-1]
    # equal and opposite loads: the linear disc alone would give symmetric translation; the
    # tension-only ligaments can only make tension stiffer
    assert tension["translation_z_mm"].iloc[-1] <= -compression["translation_z_mm"].iloc[-1] + 1e-9


def test_segment_moments_rotate_in_their_direction(model):
    for load, axis, sign in [("flexion", "y", 1), ("extension", "y", -1), ("right_lateral_bending", "x", 1),
                             ("left_axial_rotation", "z", 1)]:
        response = segment_response(model, "C3-C4", load, 39.0, 1.8, load_steps=3)
        assert sign * response[f"rotation_{axis}_deg"].iloc[-1] > 0.5, load


@pytest.mark.parametrize("spike", [float("nan"), 1e7])
def test_diverging_simulation_raises_and_writes_nothing(tmp_path, monkeypatch, spike):
    """A pulse the solver cannot follow (NaN, or a 1e6 g spike) must raise, never write results."""
    from spine_model.cases import writer as pipeline
    from spine_model.cases.config import validate_config
    bad = Pulse(np.array([0.0, 0.01, 0.011, 0.012]), np.array([0.0, 0.0, spike, 0.0]), "bad")
    monkeypatch.setattr(pipeline, "pulse_of", lambda *args, **kwargs: bad)
    config = validate_config({"whiplash": {"end_time_ms": 150.0}})
    out = tmp_path / "whiplash_8.5g_none"
    with pytest.raises(SimulationError):
        pipeline.write_whiplash_case(config, out.name, out)
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_measured_pulse_case_runs_from_csv(tmp_path):
    """A case driven by a CSV pulse named in the config writes the whole results contract."""
    from spine_model.cases.config import validate_config
    from spine_model.cases.writer import write_whiplash_case
    pulse = tmp_path / "sled.csv"
    pulse.write_text("time_ms,accel_g\n0,0\n20,2\n40,0\n")
    config = validate_config({"whiplash": {"end_time_ms": 105.0},
                              "measured_pulses": [{"name": "sled", "file": str(pulse)}]})
    out = tmp_path / "whiplash_sled_none"
    write_whiplash_case(config, out.name, out)
    assert sorted(p.name for p in out.iterdir()) == ["input.csv", "metrics.csv", "model.yaml", "poses.csv", "run.csv",
                                                      "timeseries.csv"]
    assert pd.read_csv(out / "input.csv")["velocity_m_per_s"].iloc[-1] == pytest.approx(0.5 * 2.0 * 9.81 * 0.04,
                                                                                          rel=1e-12)  # the triangle
    series = pd.read_csv(out / "timeseries.csv")
    assert np.interp(20.0, series["time_ms"], series["t1_accel_g"]) == pytest.approx(2.0, rel=1e-6)
    assert series["head_x_mm"].min() < -1.0  # the head lags behind T1


def test_symbolic_ligament_and_facet_laws_equal_the_python_laws(model):
    """The builder records the ligament and facet laws as Exudyn symbolic user functions (C++); the
    same run with Python user functions calling spine_model.laws.tissue must give the same motion. Case:
    the L3-L5 segment pair (ligaments with slack, facets that close) and C4-C6 under a rising
    extension-then-flexion moment with the base fixed, fast enough for the rate terms to act."""
    from spine_model.mbs.simulate import relative_rotations

    def moment(t):
        return np.array([0.0, 15.0 * np.sin(2 * np.pi * 10.0 * t), 0.0])

    settings = SolverSettings(end_time=0.1, step_size=1e-4, output_period=1e-3)
    for bodies in (["L3", "L4", "L5"], ["C4", "C5", "C6"]):
        results = []
        for symbolic in (True, False):
            built = build(model, BuildOptions(bodies=bodies, fixed_body=bodies[-1], rib_cage=False,
                                              body_torques={bodies[0]: moment}, symbolic_user_functions=symbolic))
            assert built.ligaments and built.facets
            run = run_dynamic(built, settings, context="symbolic check")
            results.append(np.degrees(relative_rotations(run["rotations"], bodies[0], bodies[-1])[:, 1]))
        assert np.abs(results[0]).max() > 2.0  # the segment moves into the ligament / facet range
        assert np.allclose(results[0], results[1], rtol=0.0, atol=1e-9)


def test_symbolic_articulation_law_equals_the_python_law(model):
    """The C0-C1 / C1-C2 articulation law (monotone C1 cubic through the nodes, linear beyond the
    end nodes, Kelvin-Voigt on the tangent) as an Exudyn symbolic user function gives the motion of
    the Python user function calling spine_model.laws.tissue.articulation_moment. Case: C0-C1-C2 (C2 fixed,
    ligaments off: the articulations alone) under a 5 Hz moment about all three axes, large
    enough to drive every axis of both levels through the cubic intervals on both sides of 0 and
    several beyond their end nodes (the linear continuation). Tolerance 1e-6 deg: round-off of two evaluation orders
    of the same expressions, amplified over 2000 steps."""
    from spine_model.mbs.simulate import relative_rotations

    def moment(t):
        return np.array([6.0, 6.0, 6.0]) * np.sin(2 * np.pi * 5.0 * t)

    settings = SolverSettings(end_time=0.2, step_size=1e-4, output_period=1e-3)
    bodies = ["C0", "C1", "C2"]
    results = []
    for symbolic in (True, False):
        built = build(model, BuildOptions(bodies=bodies, fixed_body="C2", ligaments=False,
                                          body_torques={"C0": moment}, symbolic_user_functions=symbolic))
        run = run_dynamic(built, settings, context="symbolic articulation check")
        results.append(np.degrees(np.stack([relative_rotations(run["rotations"], "C0", "C1"),
                                            relative_rotations(run["rotations"], "C1", "C2")])))
    symbolic_deg, python_deg = results
    branches = set()  # (level, axis, branch): 0 = below the first node, i = i-th cubic, n = beyond the last
    for i, level in enumerate(("C0-C1", "C1-C2")):
        for axis_index, axis in enumerate("xyz"):
            angles, _ = model.articulation_law(level, axis)
            reached = np.radians(symbolic_deg[i, :, axis_index])
            branches |= {(level, axis, b) for b in np.searchsorted(angles, reached)}
    for level in ("C0-C1", "C1-C2"):
        for axis in "xyz":  # every axis turns both ways: the cubics on both sides of the origin node
            assert len({b for lv, ax, b in branches if (lv, ax) == (level, axis)}) >= 3, (level, axis)
    # every branch of the 7-node laws is exercised (the flexion-extension laws have two more nodes
    # at +/-3.5 N m, 0.1 deg beyond their -1 N m node in extension: too narrow to be sampled reliably)
    nodes = len(model.articulation_law("C0-C1", "x")[0])
    assert set(range(nodes + 1)) <= {b for _, _, b in branches}
    assert np.abs(symbolic_deg - python_deg).max() < 1e-6


def test_constant_loads_and_pre_step_base_loads_equal_load_functions(model):
    """Constant body loads (3-vectors, applied without a user function) and the d'Alembert loads that
    a pre-step function sets once per step give the motion of Python load functions evaluated at
    every residual: C3 on a fixed C4 under a constant force and torque and a ramped base
    acceleration, both ways. Tolerance 1e-9 m / 1e-6 deg: round-off over 500 steps."""
    from spine_model.mbs.simulate import relative_rotations

    force, torque = np.array([20.0, 0.0, -30.0]), np.array([0.0, 1.5, 0.0])

    def ramp(t):
        return np.array([min(t / 0.02, 1.0) * 80.0, 0.0, 0.0])

    settings = SolverSettings(end_time=0.05, step_size=1e-4, output_period=1e-3)
    runs = []
    for constant in (True, False):
        loads = ({"C3": force}, {"C3": torque}) if constant else ({"C3": lambda t: force}, {"C3": lambda t: torque})
        options = BuildOptions(bodies=["C3", "C4"], fixed_body="C4", body_forces=loads[0], body_torques=loads[1],
                               base_acceleration=ramp)
        built = build(model, options)
        runs.append(run_dynamic(built, settings, context="constant load check"))
    with_constants, with_functions = runs
    angle = np.degrees(relative_rotations(with_constants["rotations"], "C3", "C4")[:, 1])
    assert np.abs(angle).max() > 1.0  # the loads move the segment
    assert np.abs(angle - np.degrees(relative_rotations(with_functions["rotations"], "C3", "C4")[:, 1])).max() < 1e-6
    assert np.abs(with_constants["positions"]["C3"] - with_functions["positions"]["C3"]).max() < 1e-9


def test_driven_base_offset_set_per_step_equals_the_python_offset_function(model):
    """The driven-base motion as a symbolic offset function whose parameters a pre-step function
    sets once per step gives the motion of the Python offset function evaluated at every residual:
    C3 on a driven C4 that translates and rotates (sagittal), both ways; and the base follows the
    prescribed motion. Tolerance 1e-9 m: round-off."""
    def motion(t):
        return np.array([0.5 * 200.0 * t * t, 0.0, 0.0, 0.0, -0.5 * 300.0 * t * t, 0.0])  # [m], [rad]

    settings = SolverSettings(end_time=0.05, step_size=1e-4, output_period=1e-3)
    runs = []
    for symbolic in (True, False):
        built = build(model, BuildOptions(bodies=["C3", "C4"], fixed_body="C4", driven_base=True, base_motion=motion,
                                          symbolic_user_functions=symbolic))
        runs.append(run_dynamic(built, settings, context="driven base check"))
    with_parameters, with_function = runs
    time_s = with_parameters["time_s"]
    base_x = with_parameters["positions"]["C4"][:, 0] - model.body("C4")["cg"][0]
    assert np.abs(base_x - 100.0 * time_s ** 2).max() < 1e-9  # the prescribed base translation
    assert np.abs(with_parameters["positions"]["C3"] - with_function["positions"]["C3"]).max() < 1e-9


def test_largest_rotation_step_detects_a_branch_jump():
    """run_static rejects a converged ramp in which a body turns by more than 60 deg in one load
    step (Newton landing on a distant, folded equilibrium) and retries with smaller steps."""
    from spine_model.mbs.simulate import MAX_STATIC_ROTATION_STEP, largest_rotation_step

    def about_y(angle_deg):
        c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])

    smooth = {"C3": np.array([about_y(a) for a in (0.0, -1.0, -2.5, -4.0)])}
    jumped = {"C3": np.array([about_y(a) for a in (0.0, -1.0, -2.5, -164.0)]), "C4": np.array([np.eye(3)] * 4)}
    assert largest_rotation_step(smooth) == pytest.approx(np.radians(1.5))
    assert largest_rotation_step(jumped) == pytest.approx(np.radians(161.5))
    assert largest_rotation_step(smooth) < MAX_STATIC_ROTATION_STEP < largest_rotation_step(jumped)


def test_rotation_vectors_of_many_matrices_equal_the_single_matrix_function():
    """simulate.rotation_vectors (all poses at once, used for every level angle) recovers known
    rotation vectors below 180 deg, including zero and tiny angles, and equals rotation_vector."""
    from scipy.spatial.transform import Rotation
    from spine_model.mbs.simulate import rotation_vector, rotation_vectors

    rng = np.random.default_rng(1)
    axes = rng.normal(size=(200, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    vectors = np.vstack([axes * rng.uniform(0.0, 3.0, size=(200, 1)), np.zeros((1, 3)), [[1e-10, 0.0, 0.0]]])
    matrices = Rotation.from_rotvec(vectors).as_matrix()
    many = rotation_vectors(matrices)
    assert np.abs(many - vectors).max() < 1e-9
    assert np.abs(many - np.array([rotation_vector(m) for m in matrices])).max() < 1e-12
