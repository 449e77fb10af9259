"""Physics of the assembled model: rest, symmetry, base motion, load signs, divergence."""
import numpy as np
import pandas as pd
import pytest

from spine_model.builder import BuildOptions, build
from spine_model.cases import run_whiplash, segment_response
from spine_model.pulses import Pulse, triangular_pulse
from spine_model.simulate import SimulationError, SolverSettings, run_dynamic, timeseries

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


def test_diverging_simulation_raises_and_writes_nothing(tmp_path):
    from spine_model.config import validate_config
    from spine_model.pipeline import write_whiplash_case
    config = validate_config({"whiplash": {"peaks_g": [45.0], "end_time_ms": 150.0},
                              "solver": {"step_size_ms": 0.5}})
    out = tmp_path / "whiplash_45.0g_none"
    with pytest.raises(SimulationError):
        write_whiplash_case(config, out.name, out)
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []
