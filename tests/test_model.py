"""Physics of the assembled model: rest, symmetry, base motion, load signs, divergence."""
import numpy as np
import pandas as pd
import pytest

from spine_model.builder import BuildOptions, build
from spine_model.cases import run_whiplash, segment_response
from spine_model.pulses import Pulse
from spine_model.simulate import SimulationError, SolverSettings, run_dynamic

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
    assert abs(shear) == pytest.approx(mass * accel, rel=0.02)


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
    import spine_model.pipeline as pipeline
    from spine_model.config import validate_config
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
    from spine_model.config import validate_config
    from spine_model.pipeline import write_whiplash_case
    pulse = tmp_path / "sled.csv"
    pulse.write_text("time_ms,accel_g\n0,0\n20,2\n40,0\n")
    config = validate_config({"whiplash": {"end_time_ms": 105.0},
                              "measured_pulses": [{"name": "sled", "file": str(pulse)}]})
    out = tmp_path / "whiplash_sled_none"
    write_whiplash_case(config, out.name, out)
    assert sorted(p.name for p in out.iterdir()) == ["metrics.csv", "model.yaml", "poses.csv", "run.csv",
                                                      "timeseries.csv"]
    series = pd.read_csv(out / "timeseries.csv")
    assert np.interp(20.0, series["time_ms"], series["t1_accel_g"]) == pytest.approx(2.0, rel=1e-6)
    assert series["head_x_mm"].min() < -1.0  # the head lags behind T1


def test_symbolic_ligament_and_facet_laws_equal_the_python_laws(model):
    """The builder records the ligament and facet laws as Exudyn symbolic user functions (C++); the
    same run with Python user functions calling spine_model.laws must give the same motion. Case:
    the L3-L5 segment pair (ligaments with slack, facets that close) and C4-C6 under a rising
    extension-then-flexion moment with the base fixed, fast enough for the rate terms to act."""
    from spine_model.simulate import relative_rotations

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


def test_largest_rotation_step_detects_a_branch_jump():
    """run_static rejects a converged ramp in which a body turns by more than 60 deg in one load
    step (Newton landing on a distant, folded equilibrium) and retries with smaller steps."""
    from spine_model.simulate import MAX_STATIC_ROTATION_STEP, largest_rotation_step

    def about_y(angle_deg):
        c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])

    smooth = {"C3": np.array([about_y(a) for a in (0.0, -1.0, -2.5, -4.0)])}
    jumped = {"C3": np.array([about_y(a) for a in (0.0, -1.0, -2.5, -164.0)]), "C4": np.array([np.eye(3)] * 4)}
    assert largest_rotation_step(smooth) == pytest.approx(np.radians(1.5))
    assert largest_rotation_step(jumped) == pytest.approx(np.radians(161.5))
    assert largest_rotation_step(smooth) < MAX_STATIC_ROTATION_STEP < largest_rotation_step(jumped)
