"""Section loads (simulate.section_load): the load that a level's passive tissues carry across the
cut between its vertebrae, checked by Newton-Euler balance of the bodies above the cut."""
import numpy as np
import pytest

from spine_model.mbs.builder import BuildOptions, build
from spine_model.model.parameters import BODIES, resolve_model
from spine_model.loading.pulses import triangular_pulse
from spine_model.mbs.simulate import (SECTION_LEVELS, SolverSettings, _loads_on_upper, add_section_sensors, level_frame,
                                      point_trajectory, run_dynamic, run_static, section_elements, section_load,
                                      timeseries)


@pytest.fixture(scope="module")
def whiplash_run():
    """8.5 g whiplash without muscles or gravity (the paper's set-up) up to just past the peak
    head extension (about 135 ms), with the accelerations of every free body recorded."""
    model = resolve_model({})
    pulse = triangular_pulse(8.5, 105.0)
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse))
    run = run_dynamic(built, SolverSettings(end_time=0.15), acceleration_bodies=tuple(b for b in BODIES if b != "T1"))
    return model, pulse, built, run


def _inertia_load_of_bodies_above(model, pulse, built, run, level):
    """Global force [N] and moment about the level centre [N m] that the part above the cut needs:
    sum of m (a_rel + a_T1) and I alpha (+ r x m a) over the bodies above (no gravity; the run is in
    the T1 frame with d'Alembert loads, so the absolute acceleration is a_rel + a_T1; planar motion:
    omega x I omega has no sagittal component, and the lateral ones are zero by symmetry)."""
    upper, _ = level.split("-")
    positions, rotations, time_s = run["positions"], run["rotations"], run["time_s"]
    centre = point_trajectory(positions, rotations, built, upper, level_frame(built, level)[0])
    base = np.array([pulse(t) for t in time_s])
    force, moment = np.zeros((len(time_s), 3)), np.zeros((len(time_s), 3))
    for body in BODIES[:BODIES.index(upper) + 1]:
        linear, angular = run["accelerations"][body]
        body_force = model.body(body)["mass"] * (linear + base)
        inertia = np.einsum("nij,jk,nlk->nil", rotations[body], np.asarray(model.body(body)["inertia"]), rotations[body])
        force += body_force
        moment += np.cross(positions[body] - centre, body_force) + np.einsum("nij,nj->ni", inertia, angular)
    return force, moment


@pytest.mark.parametrize("level", SECTION_LEVELS)
def test_section_load_balances_the_inertia_of_the_bodies_above(whiplash_run, level):
    model, pulse, built, run = whiplash_run
    force, moment = run["sections"][level]  # joint frame of the upper vertebra
    upper, _ = level.split("-")
    to_global = np.einsum("nij,jk->nik", run["rotations"][upper], level_frame(built, level)[1])
    force_global = np.einsum("nij,nj->ni", to_global, force)
    moment_global = np.einsum("nij,nj->ni", to_global, moment)
    expected_force, expected_moment = _inertia_load_of_bodies_above(model, pulse, built, run, level)
    # the loads are large at 8.5 g (hundreds of N, tens of N m), so the check is not trivial
    assert np.abs(expected_force).max() > 300.0 and np.abs(expected_moment[:, 1]).max() > 20.0
    # measured 2026-12-18: RMS residual < 0.01 N, < 0.03 N m (peaks 750-1800 N, 70-100 N m); the
    # tolerance allows for the generalized-alpha accelerations and the 0.5 ms output sampling
    assert np.sqrt(np.mean(np.sum((force_global - expected_force) ** 2, axis=1))) < 1e-3 * np.abs(expected_force).max()
    assert np.sqrt(np.mean((moment_global[:, 1] - expected_moment[:, 1]) ** 2)) < 2e-3 * np.abs(expected_moment[:, 1]).max()


def test_section_columns_are_in_the_time_series_with_their_signs(whiplash_run):
    model, pulse, built, run = whiplash_run
    series = timeseries(built, run, base_acceleration=pulse)
    for level in SECTION_LEVELS:
        for name in ("force_x", "force_z", "moment_y"):
            unit = "Nm" if name.startswith("moment") else "N"
            assert f"section_{name}_{level}_{unit}" in series.columns
    # at the C-shape peak (about 125 ms) every level is in extension: the tissues flex the upper
    # vertebra back (+My), and at C0-C1 the section load is the upper-neck load without muscles
    at_peak = series.loc[(series["time_ms"] - 125.0).abs().idxmin()]
    assert all(at_peak[f"section_moment_y_{level}_Nm"] > 10.0 for level in SECTION_LEVELS)
    assert np.allclose(series["section_moment_y_C0-C1_Nm"], series["upper_neck_moment_y_Nm"])


@pytest.mark.parametrize("torque_y, share", [(3.0, "ligaments"), (-3.0, "facets")])
def test_static_segment_section_load_balances_the_applied_load(torque_y, share):
    """C3 on a fixed C4 under a pure moment and an axial force: the C3-C4 section load on C3 must
    balance them about the disc centre. In flexion the posterior ligaments, in extension the facets
    carry part of it, so the disc alone does not balance (the elements are really summed)."""
    model = resolve_model({})
    force = np.array([0.0, 0.0, -50.0])
    torque = np.array([0.0, torque_y, 0.0])
    built = build(model, BuildOptions(bodies=["C3", "C4"], fixed_body="C4",
                                      body_forces={"C3": lambda factor: factor * force},
                                      body_torques={"C3": lambda factor: factor * torque}))
    sensors = add_section_sensors(built, ["C3-C4"])["C3-C4"]
    result = run_static(built, 10, context="section statics")
    positions, rotations = result["positions"], result["rotations"]
    section_force, section_moment = (values[-1] for values in section_load(built, sensors, positions, rotations))
    centre0, frame = level_frame(built, "C3-C4")
    rotation, position = rotations["C3"][-1], positions["C3"][-1]
    centre = point_trajectory(positions, rotations, built, "C3", centre0)[-1]
    to_joint = (rotation @ frame).T  # global -> joint frame of the upper vertebra
    expected_force = -to_joint @ force
    expected_moment = -to_joint @ (torque + np.cross(position - centre, force))
    assert np.allclose(section_force, expected_force, atol=1e-3 * np.linalg.norm(force))
    assert np.allclose(section_moment, expected_moment, atol=1e-3 * abs(torque_y))
    rigid, ligaments = section_elements(built, "C3-C4")
    disc_force, disc_moment = (values[-1] for values in _loads_on_upper(
        built, "C3-C4", rigid[:1], sensors.rigid[:1], [], [], positions, rotations, centre0))
    assert abs((to_joint @ rotation @ disc_moment)[1] - expected_moment[1]) > 0.05 * abs(torque_y), \
        f"the {share} carry no share of the load"
