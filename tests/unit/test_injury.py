"""Injury criteria on analytic signals with known answers, SAE J211 signs, bad input.

The CFC filter's SAE J211 frequency-response corridor is tested in tests/unit/test_signals.py.
"""
import numpy as np
import pandas as pd
import pytest

from spine_model import G_STANDARD
from spine_model.validation.injury import (NKM_EXTENSION_INTERCEPT_NM, NKM_FLEXION_INTERCEPT_NM, NKM_SHEAR_INTERCEPT_N,
                                           InjuryInputError, PhysiologicalRange, head_rebound_velocity, injury_table,
                                           iv_nic, nic, nkm, peak, physiological_ranges, project_to_sae_j211,
                                           relative_acceleration_from_displacement, sae_j211_to_project,
                                           write_injury_table)
from spine_model.loading.signals import SignalError

DT = 5e-4  # [s] the output period of the dynamic cases
TIME = np.arange(0.0, 0.3 + DT / 2, DT)


# --- frames ---------------------------------------------------------------------------------------
def test_sae_conversion_round_trip_and_axes():
    vectors = np.random.default_rng(1).normal(size=(20, 3))
    assert np.allclose(sae_j211_to_project(project_to_sae_j211(vectors)), vectors, atol=1e-12)
    # forward stays forward; left becomes -right; up becomes -down
    assert np.allclose(project_to_sae_j211([1.0, 2.0, 3.0]), [1.0, -2.0, -3.0], atol=1e-12)


def test_sae_signs_of_tension_and_flexion():
    # neck in tension pulls the head down (model -z): SAE tension is +Fz
    assert project_to_sae_j211([0.0, 0.0, -100.0])[2] == pytest.approx(100.0, abs=1e-9)
    # head flexed (chin down, +y in the model): the neck's restoring moment on the head is -y (model);
    # SAE J211 counts that moment as flexion, +My
    assert project_to_sae_j211([0.0, -10.0, 0.0])[1] == pytest.approx(10.0, abs=1e-9)
    # proper rotation: the cross product is kept (moments map like forces)
    a, b = np.array([1.0, 2.0, 3.0]), np.array([-0.5, 0.3, 2.0])
    assert np.allclose(np.cross(project_to_sae_j211(a), project_to_sae_j211(b)),
                       project_to_sae_j211(np.cross(a, b)), atol=1e-12)


def test_bad_vector_shape_is_rejected():
    with pytest.raises(InjuryInputError, match="3 components"):
        project_to_sae_j211([1.0, 2.0])


# --- NIC ------------------------------------------------------------------------------------------
def test_nic_of_constant_relative_acceleration_is_closed_form():
    a0 = 30.0  # [m/s^2]
    values, filtered, velocity = nic(TIME, np.full_like(TIME, a0))
    assert np.allclose(filtered, a0, rtol=1e-9)
    assert np.allclose(velocity, a0 * TIME, rtol=1e-9, atol=1e-12)
    assert np.allclose(values, 0.2 * a0 + (a0 * TIME) ** 2, rtol=1e-9)


def test_nic_of_linear_ramp_is_closed_form_away_from_the_ends():
    c = 400.0  # [m/s^3]
    values, _, velocity = nic(TIME, c * TIME)
    inner = slice(100, -100)  # the zero-phase filter's end transients
    expected = 0.2 * c * TIME + (c * TIME ** 2 / 2) ** 2
    assert np.allclose(values[inner], expected[inner], rtol=1e-4)
    assert np.allclose(velocity[inner], c * TIME[inner] ** 2 / 2, rtol=1e-3)


def test_relative_acceleration_sign_head_lagging_behind_t1_is_positive():
    # T1 accelerates forward at a0 while the head stays in space: head relative to T1 = -a0 t^2 / 2
    a0 = 50.0
    relative = relative_acceleration_from_displacement(TIME, -0.5 * a0 * TIME ** 2)
    assert np.allclose(relative, a0, rtol=1e-6)
    values, _, _ = nic(TIME, relative)
    assert values.min() > 0


def test_nic_filters_high_frequency_noise():
    a0 = 20.0
    noise = 5.0 * np.sin(2 * np.pi * 600.0 * TIME)  # far above the CFC 60 corridor
    _, filtered, _ = nic(TIME, a0 + noise)
    assert np.abs(filtered[50:-50] - a0).max() < 0.05 * 5.0


def test_peak_window():
    values = np.sin(2 * np.pi * TIME / 0.3)  # max at 75 ms
    assert peak(TIME, values) == pytest.approx((1.0, 0.075), abs=1e-6)
    value, time = peak(TIME, TIME, end_time_s=0.1)
    assert value == pytest.approx(0.1, abs=1e-9) and time == pytest.approx(0.1, abs=1e-9)
    with pytest.raises(InjuryInputError, match="no samples"):
        peak(TIME, values, end_time_s=-1.0)


# --- Nkm ------------------------------------------------------------------------------------------
def test_nkm_intercepts_and_sign_combinations():
    fx = np.array([NKM_SHEAR_INTERCEPT_N, -NKM_SHEAR_INTERCEPT_N, 0.0, 0.0, -0.5 * NKM_SHEAR_INTERCEPT_N])
    my = np.array([0.0, 0.0, NKM_FLEXION_INTERCEPT_NM, -NKM_EXTENSION_INTERCEPT_NM, -0.5 * NKM_EXTENSION_INTERCEPT_NM])
    values = nkm(fx, my)
    expected = {"Nfa": [1, 0, 1, 0, 0], "Nfp": [0, 1, 0, 0, 0], "Nea": [0, 0, 0, 1, 0], "Nep": [0, 0, 0, 0, 1]}
    for name, column in expected.items():
        assert np.allclose(values[name], column, atol=1e-12), name
    # every sample belongs to exactly one combination
    stacked = np.vstack([values[name] for name in values])
    assert np.all((stacked > 0).sum(axis=0) == 1)


def test_nkm_is_linear_in_each_load_within_a_combination():
    fx = np.linspace(-400.0, -100.0, 7)  # posterior
    my = np.linspace(-5.0, -30.0, 7)  # extension
    values = nkm(fx, my)
    assert np.allclose(values["Nep"], -fx / 845.0 - my / 47.5, rtol=1e-12)
    assert np.all(np.diff(values["Nep"]) != 0)


def test_nkm_bad_input():
    with pytest.raises(InjuryInputError, match="non-finite"):
        nkm([1.0, np.nan, 2.0], [0.0, 0.0, 0.0])
    with pytest.raises(InjuryInputError, match="samples for a time base"):
        nkm([1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 0.0])


# --- IV-NIC ---------------------------------------------------------------------------------------
def test_physiological_ranges_from_panjabi_2001_table():
    ranges = physiological_ranges()
    assert list(ranges) == ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7"]
    # the committed rom_1Nm.csv (Panjabi 2001 average curves): C0-C1 extension 19.786 deg at -1 N m
    assert ranges["C0-C1"].extension_deg == pytest.approx(19.786, abs=1e-3)
    assert ranges["C1-C2"].flexion_deg == pytest.approx(12.245, abs=1e-3)


def test_iv_nic_ratios_from_the_start_posture():
    physiological = PhysiologicalRange("C5-C6", flexion_deg=5.0, extension_deg=4.0)
    rotation = 2.0 + np.concatenate([np.linspace(0.0, 2.5, 50), np.linspace(2.5, -8.0, 100)])
    flexion, extension = iv_nic(rotation, physiological)
    assert flexion.max() == pytest.approx(0.5, abs=1e-9)
    assert extension.max() == pytest.approx(2.0, abs=1e-9)
    assert np.all((flexion == 0) | (extension == 0))


def test_range_table_errors_name_file_and_line(tmp_path):
    missing = tmp_path / "missing_columns.csv"
    missing.write_text("level,direction,rom_deg\nC0-C1,flexion_extension,26\n")
    with pytest.raises(InjuryInputError, match="missing_columns.csv: missing columns"):
        physiological_ranges(missing)
    bad = tmp_path / "bad.csv"
    bad.write_text("level,direction,rotation_at_plus_1Nm_deg,rotation_at_minus_1Nm_deg\n"
                   "C0-C1,flexion_extension,6.9,-19.8\nC1-C2,flexion_extension,12.2,3.0\n")
    with pytest.raises(InjuryInputError, match=r"bad.csv, line 3 \(C1-C2\)"):
        physiological_ranges(bad)
    with pytest.raises(InjuryInputError, match="cannot read"):
        physiological_ranges(tmp_path / "absent.csv")


# --- rebound --------------------------------------------------------------------------------------
def test_head_rebound_velocity_of_a_half_sine_excursion():
    amplitude, omega = 0.05, np.pi / 0.3  # 50 mm back and forward again in 300 ms
    velocity, time = head_rebound_velocity(TIME, -amplitude * np.sin(omega * TIME))
    assert velocity == pytest.approx(amplitude * omega, rel=1e-4)
    assert time == pytest.approx(0.3, abs=1e-9)
    assert head_rebound_velocity(TIME, -TIME)[0] == 0.0  # still moving rearward: no rebound


# --- the table ------------------------------------------------------------------------------------
def synthetic_series(a0=40.0):
    """T1 at constant a0 forward, head left behind in space; constant neck loads; one level extending."""
    return pd.DataFrame({
        "time_ms": TIME * 1e3,
        "t1_accel_g": np.full_like(TIME, a0 / G_STANDARD),
        "head_x_mm": -0.5 * a0 * TIME ** 2 * 1e3,
        "upper_neck_force_x_N": np.full_like(TIME, 200.0),  # model frame: forward push on the head
        "upper_neck_force_y_N": np.zeros_like(TIME),
        "upper_neck_force_z_N": np.full_like(TIME, -300.0),  # pulls the head down: tension
        "upper_neck_moment_x_Nm": np.zeros_like(TIME),
        "upper_neck_moment_y_Nm": np.full_like(TIME, 9.5),  # model +y: SAE -My, extension
        "upper_neck_moment_z_Nm": np.zeros_like(TIME),
        "rotation_C5-C6_deg": -np.linspace(0.0, 4.456, len(TIME)),
    })


def test_injury_table_values_from_analytic_series():
    a0 = 40.0
    table = injury_table(synthetic_series(a0)).set_index("criterion")
    assert list(table.columns) == ["value", "unit", "time_ms", "source"]
    assert table.loc["NIC_max", "value"] == pytest.approx(0.2 * a0 + (a0 * 0.3) ** 2, rel=1e-6)
    assert table.loc["NIC_max", "time_ms"] == pytest.approx(300.0, abs=1e-6)
    assert table.loc["NIC_max", "unit"] == "m^2/s^2"
    assert table.loc["T1_accel_x_peak", "value"] == pytest.approx(a0 / G_STANDARD, rel=1e-9)
    assert table.loc["upper_neck_Fx_max", "value"] == pytest.approx(200.0, rel=1e-12)
    assert table.loc["upper_neck_Fz_max", "value"] == pytest.approx(300.0, rel=1e-12)  # tension +
    assert table.loc["upper_neck_My_min", "value"] == pytest.approx(-9.5, rel=1e-12)  # extension -
    assert table.loc["Nea", "value"] == pytest.approx(200.0 / 845.0 + 9.5 / 47.5, rel=1e-12)
    assert table.loc["Nfa", "value"] == 0.0 and table.loc["Nep", "value"] == 0.0
    assert table.loc["Nkm_max", "value"] == pytest.approx(table.loc["Nea", "value"], rel=1e-12)
    assert "Nea" in table.loc["Nkm_max", "source"]
    assert table.loc["IV-NIC_extension_C5-C6", "value"] == pytest.approx(1.0, abs=1e-6)
    assert table.loc["IV-NIC_flexion_C5-C6", "value"] == 0.0
    assert "IV-NIC_extension_C0-C1" not in table.index  # no channel, no row
    assert all(table["source"].str.len() > 10)


def test_nic_window_limits_the_maximum():
    table = injury_table(synthetic_series(), nic_end_time_s=0.1).set_index("criterion")
    assert table.loc["NIC_max", "value"] == pytest.approx(0.2 * 40.0 + (40.0 * 0.1) ** 2, rel=1e-6)
    assert "t <= 100 ms" in table.loc["NIC_max", "source"]


def test_injury_table_bad_input():
    with pytest.raises(InjuryInputError, match="no time_ms"):
        injury_table(pd.DataFrame({"head_x_mm": [0.0, 1.0, 2.0]}))
    with pytest.raises(InjuryInputError, match="none of the channels"):
        injury_table(pd.DataFrame({"time_ms": TIME * 1e3}))
    series = synthetic_series()
    series.loc[10, "head_x_mm"] = np.nan
    with pytest.raises(InjuryInputError, match="non-finite"):
        injury_table(series)
    series = synthetic_series()
    series.loc[10, "time_ms"] = series.loc[9, "time_ms"]  # a repeated time
    with pytest.raises(InjuryInputError, match="strictly increasing"):
        injury_table(series)


def test_writer_writes_all_or_nothing(tmp_path):
    path = tmp_path / "injury.csv"
    written = write_injury_table(synthetic_series(), path)
    assert pd.read_csv(path)["criterion"].tolist() == written["criterion"].tolist()
    bad = tmp_path / "bad" / "injury.csv"
    bad.parent.mkdir()
    with pytest.raises(InjuryInputError, match=str(bad)):
        write_injury_table(pd.DataFrame({"time_ms": TIME * 1e3}), bad)
    assert list(bad.parent.iterdir()) == []


# --- the upper-neck load of the model: static equilibrium of the head ----------------------------
def _static_upper_neck(force, torque, ligaments, articulation_scale=1.0):
    """Static C0 on a fixed C1 under a load at the head CG: (neck force and moment on the head at
    the OC from all C0-C1 elements, the same from the articulation alone, the loads that balance the
    applied one), head frame."""
    from spine_model.mbs.builder import BuildOptions, build
    from spine_model.model.parameters import resolve_model
    from spine_model.mbs.simulate import add_upper_neck_sensors, run_static, upper_neck_load

    model = resolve_model({})
    if articulation_scale != 1.0:
        # a softer C0-C1 articulation (moments scaled), so that a moderate load closes the contacts
        nodes = model.articulation_nodes.copy()
        nodes.loc[nodes["level"] == "C0-C1", "moment_Nm"] *= articulation_scale
        model.articulation_nodes = nodes
    built = build(model, BuildOptions(bodies=["C0", "C1"], fixed_body="C1", ligaments=ligaments,
                                      body_forces={"C0": lambda factor: factor * force},
                                      body_torques={"C0": lambda factor: factor * torque}))
    sensors = add_upper_neck_sensors(built)
    result = run_static(built, 10, context="upper-neck statics")
    total = [values[-1] for values in upper_neck_load(built, sensors, result["positions"], result["rotations"])]
    articulation = [values[-1] for values in upper_neck_load(built, sensors[:1], result["positions"], result["rotations"])]
    rotation, position = result["rotations"]["C0"][-1], result["positions"]["C0"][-1]
    # equilibrium of the head: neck load + applied load = 0, moments about the (displaced) OC
    oc = position + rotation @ (model.joint_centre("C0-C1") - model.body("C0")["cg"])
    balance = [-rotation.T @ force, -rotation.T @ (torque + np.cross(position - oc, force))]
    return total, articulation, balance


@pytest.mark.parametrize("force, torque", [
    (np.array([50.0, 0.0, -100.0]), np.array([0.0, 2.0, 0.0])),  # forward push, flexion
    (np.array([-80.0, 0.0, 40.0]), np.array([0.0, -0.6, 0.0])),  # rearward, tension, extension
])
def test_upper_neck_load_of_the_articulation_balances_the_applied_load(force, torque):
    (neck_force, neck_moment), _, (expected_force, expected_moment) = _static_upper_neck(force, torque, False)
    assert np.allclose(neck_force, expected_force, atol=1e-3 * np.linalg.norm(force))
    assert np.allclose(neck_moment, expected_moment, atol=1e-3 * np.linalg.norm(expected_moment))


def test_upper_neck_load_includes_the_closed_bony_contact():
    # -15 N m extension on an articulation 30x softer than calibrated closes the C0-C1 posterior
    # bony contacts (the calibrated law is stiff beyond Nightingale's 3.5 N m: they would need > 100 N m)
    force, torque = np.array([0.0, 0.0, -40.0]), np.array([0.0, -15.0, 0.0])
    (neck_force, neck_moment), articulation, (expected_force, expected_moment) = _static_upper_neck(
        force, torque, True, articulation_scale=0.03)
    tolerance = 2e-3 * np.linalg.norm(expected_moment)
    # the contacts carry a share of the load: the articulation alone does not balance it
    assert np.linalg.norm(articulation[1] - expected_moment) > 10 * tolerance
    assert np.allclose(neck_force, expected_force, atol=2e-3 * np.linalg.norm(force) + 0.05)
    assert np.allclose(neck_moment, expected_moment, atol=tolerance)


def _head_balance(muscles: str | None, end_time: float):
    """8.5 g whiplash without gravity, run with the head's accelerations recorded: (neck force on
    the head, global; m a_head; neck My about the OC, global; I alpha - (OC - CG) x F, y)."""
    from spine_model.mbs.builder import BuildOptions, build
    from spine_model.mbs.musculature import Musculature, equilibrate
    from spine_model.model.parameters import BODIES, resolve_model
    from spine_model.loading.pulses import triangular_pulse
    from spine_model.mbs.simulate import SolverSettings, run_dynamic, timeseries

    model = resolve_model({})
    pulse = triangular_pulse(8.5, 105.0)
    musculature = None if muscles is None else Musculature(model, muscles)
    options = BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse, musculature=musculature)
    start = None if musculature is None else equilibrate(model, musculature, options).coordinates
    built = build(model, options)
    run = run_dynamic(built, SolverSettings(end_time=end_time), acceleration_bodies=("C0",), initial_coordinates=start)
    series = timeseries(built, run, base_acceleration=pulse)
    rotation = run["rotations"]["C0"]
    force = np.einsum("nij,nj->ni", rotation, series[[f"upper_neck_force_{a}_N" for a in "xyz"]].to_numpy())
    moment = np.einsum("nij,nj->ni", rotation, series[[f"upper_neck_moment_{a}_Nm" for a in "xyz"]].to_numpy())
    linear, angular = run["accelerations"]["C0"]  # relative to the moving T1 frame (d'Alembert loads)
    head = model.body("C0")
    inertia_force = head["mass"] * (linear + np.array([pulse(t) for t in run["time_s"]]))
    # about the CG: I alpha + omega x I omega; planar motion about y: omega x I omega has no y part
    inertia = np.einsum("nij,jk,nlk->nil", rotation, head["inertia"], rotation)
    lever = run["positions"]["C0"] + np.einsum("nij,j->ni", rotation, model.joint_centre("C0-C1") - head["cg"])
    lever = lever - run["positions"]["C0"]
    expected_my = np.einsum("nij,nj->ni", inertia, angular)[:, 1] - np.cross(lever, force)[:, 1]
    return force, inertia_force, moment[:, 1], expected_my


def test_upper_neck_load_is_the_head_inertia_load_in_the_whiplash_case():
    """Dynamic equilibrium of the head, 8.5 g whiplash without muscles (no gravity): the neck's force
    on the head is m a_head (absolute) and its moment about the OC balances I alpha - (OC - CG) x F."""
    force, inertia_force, my, expected_my = _head_balance(None, 0.15)
    assert np.abs(force - inertia_force).max() < 1e-3 * np.abs(inertia_force).max()  # found: 3e-9 relative
    assert np.abs(my - expected_my).max() < 2e-3 * np.abs(expected_my).max()  # found: 3e-4


def test_upper_neck_load_includes_the_muscles():
    """With passive muscles the neck's load on the head includes the muscles' share: the head's
    dynamic equilibrium holds within the one-step lag of the muscle loads."""
    # the muscles' share reaches about 860 N and 76 N m here. Found: largest error 2.1 % of the peak
    # (11 N, 1.6 N m) at 108 ms, just after the pulse ends, where the muscle tension, recorded per
    # step and lagging the solver by one step (spine_model.mbs.musculature), changes fastest; 0.4 % RMS
    force, inertia_force, my, expected_my = _head_balance("passive", 0.15)
    assert np.abs(force - inertia_force).max() < 0.03 * np.abs(inertia_force).max()
    assert np.abs(my - expected_my).max() < 0.03 * np.abs(expected_my).max()


def test_case_writer_reads_the_time_series_and_picks_the_t1_column(tmp_path):
    from spine_model.validation.injury import write_case_injury

    series = synthetic_series().rename(columns={"head_x_mm": "head_x_t1_mm"})
    series["head_x_mm"] = 0.0  # whole spine: relative to the sacrum, not the NIC channel
    series.to_csv(tmp_path / "timeseries.csv", index=False, float_format="%.6g")  # the pipeline's rounding
    table = write_case_injury(tmp_path).set_index("criterion")
    assert (tmp_path / "injury.csv").exists()
    assert "head_x_t1_mm" in table.loc["NIC_max", "source"]
    # 6 significant digits of a 1.8 m displacement, differentiated twice: within 1 % (found 0.7 %);
    # the pipeline should pass the in-memory series (write_injury_table) instead
    assert table.loc["NIC_max", "value"] == pytest.approx(0.2 * 40.0 + (40.0 * 0.3) ** 2, rel=1e-2)
    with pytest.raises(InjuryInputError, match="timeseries.csv: cannot read"):
        write_case_injury(tmp_path / "absent")


def test_a_non_uniform_time_base_is_resampled_with_the_same_criteria():
    """Output times on the solver's step grid (0.4 / 0.6 ms spacing for a 0.5 ms output period at
    h = 0.2 ms) give the criteria of the uniformly sampled signal, with the resampling named."""
    uniform_ms = np.arange(0.0, 300.0 + 1e-9, 0.5)
    jittered_ms = np.round(uniform_ms / 0.2) * 0.2  # the step grid nearest to each output time
    def head_x(t_ms):  # a retraction and rebound, mm
        return -50.0 * np.sin(np.pi * np.clip(t_ms, 0, 200) / 200.0) ** 2
    uniform = injury_table(pd.DataFrame({"time_ms": uniform_ms, "head_x_mm": head_x(uniform_ms)}), ranges={})
    jittered = injury_table(pd.DataFrame({"time_ms": jittered_ms, "head_x_mm": head_x(jittered_ms)}), ranges={})
    a, b = uniform.set_index("criterion"), jittered.set_index("criterion")
    assert b.loc["NIC_max", "value"] == pytest.approx(a.loc["NIC_max", "value"], rel=0.02)
    assert "resampled" in b.loc["NIC_max", "source"] and "resampled" not in a.loc["NIC_max", "source"]
    with pytest.raises(InjuryInputError, match="strictly increasing"):
        injury_table(pd.DataFrame({"time_ms": [0.0, 1.0, 1.0, 2.0], "head_x_mm": [0.0] * 4}), ranges={})


# --- NIC at the occipital condyles: rigid-body transfer -------------------------------------------
def _planar_motion(time_s):
    """An analytic planar head motion: CG x(t) = X sin(w t), pitch(t) = P sin(v t) (flexion +)."""
    amplitude, w, pitch_amplitude, v = 0.04, 2 * np.pi / 0.3, 0.6, 2 * np.pi / 0.2
    x = amplitude * np.sin(w * time_s)
    ddx = -amplitude * w ** 2 * np.sin(w * time_s)
    pitch = pitch_amplitude * np.sin(v * time_s)
    dpitch = pitch_amplitude * v * np.cos(v * time_s)
    ddpitch = -pitch_amplitude * v ** 2 * np.sin(v * time_s)
    return x, ddx, pitch, dpitch, ddpitch


def _analytic_point_x_acceleration(ddx, pitch, dpitch, ddpitch, offset):
    """d^2/dt^2 of x_P = x_CG + cos(p) r_x + sin(p) r_z (R_y(p) applied to r, first row)."""
    rx, rz = offset[0], offset[2]
    return (ddx + (-np.sin(pitch) * ddpitch - np.cos(pitch) * dpitch ** 2) * rx
            + (np.cos(pitch) * ddpitch - np.sin(pitch) * dpitch ** 2) * rz)


def test_rigid_body_transfer_equals_the_second_derivative_of_the_point_path():
    from spine_model.validation.injury import rigid_body_point_acceleration, sagittal_rotation_matrices
    x, ddx, pitch, dpitch, ddpitch = _planar_motion(TIME)
    offset = np.array([-0.0173, 0.0, -0.063])
    zeros = np.zeros_like(TIME)
    acceleration = rigid_body_point_acceleration(np.stack([ddx, zeros, zeros], -1),
                                                 np.stack([zeros, dpitch, zeros], -1),
                                                 np.stack([zeros, ddpitch, zeros], -1),
                                                 np.einsum("nij,j->ni", sagittal_rotation_matrices(pitch), offset))
    expected = _analytic_point_x_acceleration(ddx, pitch, dpitch, ddpitch, offset)
    assert np.allclose(acceleration[:, 0], expected, rtol=0, atol=1e-9 * np.abs(expected).max())


def test_rigid_body_transfer_in_three_dimensions_is_centripetal_for_a_steady_spin():
    from spine_model.validation.injury import rigid_body_point_acceleration
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    omega = 12.0 * axis  # [rad/s], steady: alpha = 0
    offset = np.array([0.05, -0.02, 0.03])
    perpendicular = offset - axis * (axis @ offset)  # from the spin axis to the point
    acceleration = rigid_body_point_acceleration(np.zeros(3), omega, np.zeros(3), offset)[0]
    assert np.allclose(acceleration, -144.0 * perpendicular, atol=1e-12)  # |omega|^2 d, towards the axis
    # a pure angular acceleration from rest: tangential, alpha x r
    tangential = rigid_body_point_acceleration(np.zeros(3), np.zeros(3), 50.0 * axis, offset)[0]
    assert np.allclose(tangential, np.cross(50.0 * axis, offset), atol=1e-12)
    assert abs(tangential @ offset) < 1e-12
    with pytest.raises(InjuryInputError, match="offset"):
        rigid_body_point_acceleration(np.zeros(3), omega, np.zeros(3), [0.0, np.nan, 0.0])


def test_oc_relative_acceleration_from_sampled_head_motion():
    from spine_model.validation.injury import oc_relative_acceleration
    x, ddx, pitch, dpitch, ddpitch = _planar_motion(TIME)
    offset = np.array([-0.0173, 0.0, -0.063])
    computed = oc_relative_acceleration(TIME, x, pitch, offset)
    expected = -_analytic_point_x_acceleration(ddx, pitch, dpitch, ddpitch, offset)  # T1 at rest
    inner = slice(2, -2)  # one-sided differences at the ends
    # two central differences at 0.5 ms of signals with periods of 200-300 ms: O(h^2) error, found 6.7e-5
    assert np.allclose(computed[inner], expected[inner], rtol=0, atol=2e-3 * np.abs(expected).max())


def test_nic_at_the_oc_equals_the_cg_value_without_head_rotation_and_differs_with_it():
    series = synthetic_series()
    series["head_rotation_deg"] = 0.0
    table = injury_table(series).set_index("criterion")
    assert table.loc["NIC_OC_max", "value"] == pytest.approx(table.loc["NIC_max", "value"], rel=1e-12)
    assert "occipital condyles" in table.loc["NIC_OC_max", "source"]
    # constant head angular acceleration alpha from rest: the OC (63 mm below the CG, r_z < 0) gains
    # a_x = alpha r_z - omega^2 r_x at small angles; alpha = 100 rad/s^2 is 6.3 m/s^2 at t = 0
    alpha = 100.0
    series["head_rotation_deg"] = np.degrees(0.5 * alpha * TIME ** 2)
    offset = np.array([0.0, 0.0, -0.063])
    rotating = injury_table(series, oc_offset_m=offset).set_index("criterion")
    assert rotating.loc["NIC_OC_max", "value"] != pytest.approx(table.loc["NIC_max", "value"], rel=1e-3)
    from spine_model.validation.injury import oc_relative_acceleration
    relative = oc_relative_acceleration(TIME, series["head_x_mm"].to_numpy() * 1e-3,
                                        np.radians(series["head_rotation_deg"].to_numpy()), offset)
    # at t = 0 (pitch 0, omega 0): a_OC,x = a_CG,x + alpha r_z = a_CG,x - 6.3, so a_rel = 40 + 6.3 m/s^2
    assert relative[0] == pytest.approx(40.0 + alpha * 0.063, rel=1e-6)


def test_head_oc_offset_is_the_model_geometry():
    from spine_model.validation.injury import head_oc_offset
    from spine_model.model.parameters import resolve_model
    model = resolve_model()
    expected = model.joint_centre("C0-C1") - model.body("C0")["cg"]
    assert np.allclose(head_oc_offset(), expected, atol=1e-12)
    assert expected[2] < 0  # the condyles lie below the head CG


def test_injury_curves_match_the_table_maxima():
    from spine_model.validation.injury import injury_curves
    series = synthetic_series()
    series["head_rotation_deg"] = np.degrees(0.5 * 100.0 * TIME ** 2)
    table = injury_table(series).set_index("criterion")
    curves = injury_curves(series)
    assert curves["NIC_CG_m2_per_s2"].max() == pytest.approx(table.loc["NIC_max", "value"], rel=1e-12)
    assert curves["NIC_OC_m2_per_s2"].max() == pytest.approx(table.loc["NIC_OC_max", "value"], rel=1e-12)
    assert curves["Nkm"].max() == pytest.approx(table.loc["Nkm_max", "value"], rel=1e-12)
    assert set(curves["Nkm_combination"]) == {"Nea"}
    assert curves["My_Nm"].iloc[0] == pytest.approx(-9.5, abs=1e-12)


def test_nic_over_the_t1_pulse_ends_with_the_last_nonzero_input_sample():
    series = synthetic_series()
    series.loc[series["time_ms"] > 100.0 + 1e-9, "t1_accel_g"] = 0.0  # the input ends at 100 ms
    series["head_rotation_deg"] = 0.0
    table = injury_table(series).set_index("criterion")
    # NIC(t) = 0.2 a0 + (a0 t)^2 rises to the end: over the pulse its maximum is at 100 ms
    assert table.loc["NIC_pulse_max", "value"] == pytest.approx(0.2 * 40.0 + (40.0 * 0.1) ** 2, rel=1e-6)
    assert table.loc["NIC_pulse_max", "time_ms"] == pytest.approx(100.0, abs=1e-9)
    assert table.loc["NIC_OC_pulse_max", "value"] == pytest.approx(table.loc["NIC_pulse_max", "value"], rel=1e-12)
    assert table.loc["NIC_max", "value"] == pytest.approx(0.2 * 40.0 + (40.0 * 0.3) ** 2, rel=1e-6)
    assert "t <= 100 ms" in table.loc["NIC_pulse_max", "source"]
    # no input column (NBDL: driven T1 motion): no pulse-window rows
    assert "NIC_pulse_max" not in injury_table(series.drop(columns="t1_accel_g")).set_index("criterion").index


def test_head_pitch_adds_the_t1_angle_where_t1_rotates():
    from spine_model.validation.injury import head_pitch_deg
    series = pd.DataFrame({"time_ms": [0.0, 1.0, 2.0], "head_rotation_deg": [1.0, 2.0, 3.0]})
    assert np.allclose(head_pitch_deg(series), [1.0, 2.0, 3.0])  # T1 translates only: the head angle itself
    series["t1_angle_deg"] = [0.0, -0.5, -1.0]  # NBDL: the head on a turning T1
    assert np.allclose(head_pitch_deg(series), [1.0, 1.5, 2.0])
    assert head_pitch_deg(series.drop(columns="head_rotation_deg")) is None
