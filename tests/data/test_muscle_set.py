"""Tests of the HYOID-derived muscle set (spine_model/model/data/muscles.csv, muscle_paths.csv) and of the
path mechanics in spine_model.laws.muscle_paths.

The tables are produced by derivation/muscles.py from shared/reference_sources (see
spine_model/model/data/muscle_provenance.yaml). Tests that need that folder are skipped without it; the
others read only the committed tables (plus small synthetic .osim snippets).
"""
from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spine_model import REPO
from derivation import muscles as muscle_derivation
import yaml

from spine_model.mbs.musculature import muscle_parameters, muscle_path_points
from spine_model.laws.muscle import muscle_force, rigid_tendon_fibre_kinematics
from spine_model.laws.muscle_paths import (path_length, path_length_and_velocity, path_point_forces,
                                           path_point_velocities, path_points)
from numeric_compare import DERIVED_TABLES, assert_files_match

DATA = REPO / "spine_model" / "model" / "data"
DERIVATION = "derivation.muscles"
SHARED = REPO.parent / "shared"
HYOID = SHARED / "reference_sources" / "opensim_HYOID_Mortensen2018_neck"
OSIM = HYOID / "HYOID_1.2_ScaledStrenght_UpdatedInertia.osim"
OUTPUTS = ["muscles.csv", "muscle_paths.csv", "muscle_provenance.yaml"]
needs_shared = pytest.mark.skipif(not OSIM.is_file(), reason=f"HYOID reference sources not available at {HYOID}")
MIRROR = np.diag([1.0, -1.0, 1.0])




@pytest.fixture(scope="module")
def muscles() -> pd.DataFrame:
    return pd.read_csv(DATA / "muscles.csv", dtype={"included": str, "note": str}, keep_default_na=False)


@pytest.fixture(scope="module")
def paths() -> pd.DataFrame:
    return pd.read_csv(DATA / "muscle_paths.csv")


@pytest.fixture(scope="module")
def bodies() -> pd.DataFrame:
    return pd.read_csv(DATA / "bodies.csv").set_index("body")


@pytest.fixture(scope="module")
def provenance() -> dict:
    return yaml.safe_load((DATA / "muscle_provenance.yaml").read_text(encoding="utf-8"))


# --------------------------------------------------------------------------------------------
# reproduction and counts against the .osim
# --------------------------------------------------------------------------------------------
@needs_shared
def test_script_reproduces_committed_files(tmp_path):
    subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(SHARED), "--out", str(tmp_path), "--quiet"],
                   check=True, cwd=REPO, timeout=300)
    for name in OUTPUTS:
        assert_files_match(tmp_path / name, DATA / name, DERIVED_TABLES)


@needs_shared
def test_muscle_and_point_count_match_osim(muscles, paths):
    fs = ET.parse(OSIM).getroot().find("Model/ForceSet/objects")
    osim = [m for m in fs if "Muscle" in m.tag]
    assert [m.get("name") for m in osim] == list(muscles.name)
    n_points = {m.get("name"): len(list(m.find("GeometryPath/PathPointSet/objects"))) for m in osim}
    assert n_points == dict(zip(muscles.name, muscles.n_points))
    assert len(paths) == sum(n_points.values())


@needs_shared
def test_raw_left_right_asymmetry_is_small_and_reported(provenance):
    res = muscle_derivation.derive(SHARED)
    worst = max(v["max_m"] for v in res["pair_asymmetry"].values())
    assert worst < 2e-3, "HYOID left/right muscle points should mirror within 2 mm"
    assert provenance["summary"]["worst_left_right_asymmetry_m"] == pytest.approx(worst, abs=1e-7)


def test_counts_recorded(muscles, provenance):
    s = provenance["summary"]
    assert len(muscles) == s["n_muscles_osim"] == 72
    assert (muscles.included == "true").sum() == s["n_included"]
    assert set(muscles.name[muscles.included == "false"]) == set(s["excluded"])


# --------------------------------------------------------------------------------------------
# table content
# --------------------------------------------------------------------------------------------
def test_included_muscles_have_positive_parameters(muscles):
    inc = muscles[muscles.included == "true"]
    assert (inc.max_isometric_force_N > 0).all()
    assert (inc.optimal_fibre_length_m > 0).all()
    assert (inc.tendon_slack_length_m > 0).all()
    assert ((inc.pennation_at_optimal_rad >= 0) & (inc.pennation_at_optimal_rad < np.pi / 2)).all()
    assert set(muscles.included) <= {"true", "false"}


def test_included_muscles_span_two_bodies(muscles, paths, bodies):
    assert set(paths.body) <= set(bodies.index)
    for row in muscles.itertuples():
        p = paths[paths.muscle == row.name]
        assert list(p.point_index) == list(range(row.n_points)), row.name
        if row.included == "true":
            assert row.n_points >= 2 and p.body.nunique() >= 2, row.name
        else:
            assert row.note.startswith("EXCLUDED"), f"{row.name}: excluded without a reason"


def test_body_mapping(paths):
    expected = {"skull": "C0", "jaw": "C0", **{f"cerv{k}": f"C{k}" for k in range(1, 8)},
                **{b: "T1" for b in ("spine", "ribcage", "rscapula", "lscapula", "rclavicle", "lclavicle")}}
    for r in paths.itertuples():
        assert expected[r.osim_body] == r.body


def test_left_right_pairs_mirror(muscles, paths):
    by_name = muscles.set_index("name")
    left = muscles[muscles.side == "left"]
    assert len(left) == len(muscles) // 2
    cols = ["max_isometric_force_N", "optimal_fibre_length_m", "tendon_slack_length_m", "pennation_at_optimal_rad",
            "group", "n_points", "mtu_length_rest_m", "passive_force_rest_N"]
    for row in left.itertuples():
        right = row.mirror_of
        assert by_name.loc[right, "mirror_of"] == row.name
        assert list(by_name.loc[right, cols]) == [getattr(row, c) for c in cols], row.name
        pl, pr = muscle_path_points(paths, row.name), muscle_path_points(paths, right)
        np.testing.assert_allclose(pl, pr @ MIRROR, atol=1e-9, err_msg=row.name)
        assert pl[:, 1].mean() > 0 > pr[:, 1].mean(), f"{row.name}: left muscle must lie at y > 0"


def test_paper_groups(muscles, provenance):
    groups = set(muscles.group)
    assert "erectorspinae" in groups and "multifidus" not in groups
    assert provenance["paper_groups"]["erector_spinae"]["present"] is True
    assert provenance["paper_groups"]["multifidus"]["present"] is False


def test_rest_state_columns_reproduce_from_paths(muscles, paths, provenance):
    total = 0.0
    for row in muscles.itertuples():
        L = path_length(muscle_path_points(paths, row.name))
        assert L == pytest.approx(row.mtu_length_rest_m, abs=1e-6), row.name
        params = muscle_parameters(row)
        lm, _, alpha = rigid_tendon_fibre_kinematics(row.mtu_length_rest_m, 0.0, params)
        tol_norm = 1e-7 / params.optimal_fibre_length + 1e-6  # committed lengths are rounded to 1e-7 m
        assert lm / params.optimal_fibre_length == pytest.approx(row.normalised_fibre_length_rest, abs=tol_norm)
        assert alpha == pytest.approx(row.pennation_rest_rad, abs=tol_norm)
        f = muscle_force(row.mtu_length_rest_m, 0.0, 0.0, params)
        # the committed length is rounded to 1e-7 m; the passive curve's slope is at most 2/0.7 F_max / l_opt
        tol = 2.0 / 0.7 * params.max_isometric_force * 1e-7 / params.optimal_fibre_length + 1e-6
        assert f == pytest.approx(row.passive_force_rest_N, abs=tol), row.name
        assert f >= 0.0
        total += row.passive_force_rest_N * (row.included == "true")
    assert total == pytest.approx(provenance["summary"]["total_passive_force_rest_N"], abs=1e-4)


# --------------------------------------------------------------------------------------------
# path mechanics
# --------------------------------------------------------------------------------------------
def _rotation(axis_angle) -> np.ndarray:
    theta = np.linalg.norm(axis_angle)
    if theta == 0.0:
        return np.eye(3)
    k = axis_angle / theta
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K


def test_point_forces_are_a_closed_system():
    rng = np.random.default_rng(1)
    for n in (2, 3, 6):
        pts = rng.normal(size=(n, 3)) * 0.05
        T = 123.4
        F = path_point_forces(pts, T)
        np.testing.assert_allclose(F.sum(axis=0), 0.0, atol=1e-12)
        np.testing.assert_allclose(np.cross(pts, F).sum(axis=0), 0.0, atol=1e-12)  # no net moment either
        assert np.linalg.norm(F[0]) == pytest.approx(T) and np.linalg.norm(F[-1]) == pytest.approx(T)
        e = np.diff(pts, axis=0)
        e /= np.linalg.norm(e, axis=1)[:, None]
        for i in range(1, n - 1):  # via point: T (unit vector to next + unit vector to previous)
            np.testing.assert_allclose(F[i], T * (e[i] - e[i - 1]), atol=1e-12)
        assert np.dot(F[0], pts[1] - pts[0]) > 0  # the origin is pulled towards the path


def test_point_forces_of_committed_muscles_sum_to_zero(muscles, paths):
    for row in muscles[muscles.included == "true"].itertuples():
        F = path_point_forces(muscle_path_points(paths, row.name), row.max_isometric_force_N)
        np.testing.assert_allclose(F.sum(axis=0), 0.0, atol=1e-9 * row.max_isometric_force_N)


@pytest.mark.parametrize("moving", ["C4", "C0", "T1"])
def test_length_rate_matches_finite_difference(paths, bodies, moving):
    """Random rigid motion of one body carrying points of long_col_c1thx (8 points on T1, C7 ... C1) or of
    a head-to-thorax muscle; dL/dt from point velocities equals the central difference of L."""
    rng = np.random.default_rng(7)
    name = "long_col_c1thx" if moving != "C0" else "stern_mast"
    p = paths[paths.muscle == name].sort_values("point_index")
    assert moving in set(p.body)
    cg = bodies.loc[p.body, ["cg_x_m", "cg_y_m", "cg_z_m"]].to_numpy()
    local = p[["x_m", "y_m", "z_m"]].to_numpy() - cg  # body frames parallel to global at the CG at t = 0
    on = (p.body == moving).to_numpy()
    R0 = _rotation(rng.normal(size=3) * 0.3)
    u, w = rng.normal(size=3) * 0.5, rng.normal(size=3) * 3.0  # m/s, rad/s (global axes)

    def pose(t):
        R = np.repeat(np.eye(3)[None], len(p), axis=0)
        r = cg.copy()
        R[on] = _rotation(w * t) @ R0
        r[on] = cg[on] + u * t
        return r, R

    h = 1e-6
    lengths = [path_length(path_points(local, *pose(t))) for t in (-h, h)]
    r, R = pose(0.0)
    pts = path_points(local, r, R)
    vel = path_point_velocities(local, R, np.where(on[:, None], u, 0.0), np.where(on[:, None], w, 0.0))
    L, Ldot = path_length_and_velocity(pts, vel)
    assert L == pytest.approx(path_length(pts))
    assert Ldot == pytest.approx((lengths[1] - lengths[0]) / (2 * h), rel=1e-6, abs=1e-9)
    assert abs(Ldot) > 1e-3  # the motion does change the length
    T = 50.0  # power of the point forces = -T dL/dt
    assert np.sum(path_point_forces(pts, T) * vel) == pytest.approx(-T * Ldot, rel=1e-9)


def test_path_points_identity_pose():
    local = np.array([[0.01, 0.0, 0.0], [0.0, 0.02, 0.0]])
    r = np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 0.0]])
    np.testing.assert_allclose(path_points(local, r, np.eye(3)), r + local)
    Rz = _rotation(np.array([0.0, 0.0, np.pi / 2]))
    np.testing.assert_allclose(path_points(local, r, Rz), r + np.array([[0.0, 0.01, 0.0], [-0.02, 0.0, 0.0]]),
                               atol=1e-15)


def test_degenerate_segment_raises():
    with pytest.raises(ValueError, match="segment 1"):
        path_point_forces(np.array([[0.0, 0, 0], [1.0, 0, 0], [1.0, 0, 0]]), 1.0)
    with pytest.raises(ValueError):
        path_length(np.zeros((1, 3)))


# --------------------------------------------------------------------------------------------
# reader: conditional / moving points and wrap objects (synthetic .osim, no shared data needed)
# --------------------------------------------------------------------------------------------
_SYNTHETIC = """<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
<Model name="m">
<ForceSet name="forceset">
<objects>
<Millard2012EquilibriumMuscle name="mus">
<GeometryPath name="geometrypath">
<PathPointSet>
<objects>
<PathPoint name="p0">
<socket_parent_frame>/bodyset/skull</socket_parent_frame>
<location>0.01 0.02 0.03</location>
</PathPoint>
<ConditionalPathPoint name="c1">
<socket_parent_frame>/bodyset/cerv2</socket_parent_frame>
<location>0.0 0.0 0.0</location>
<socket_coordinate>/jointset/j/q</socket_coordinate>
<range>-0.5 0.5</range>
</ConditionalPathPoint>
<MovingPathPoint name="m2">
<socket_parent_frame>/bodyset/cerv5</socket_parent_frame>
<socket_x_coordinate>/jointset/j/q</socket_x_coordinate>
<socket_y_coordinate>/jointset/j/q</socket_y_coordinate>
<socket_z_coordinate>/jointset/j/q</socket_z_coordinate>
<x_location>
<LinearFunction>
<coefficients>2 0.01</coefficients>
</LinearFunction>
</x_location>
<y_location>
<Constant>
<value>0.05</value>
</Constant>
</y_location>
<z_location>
<Constant>
<value>-0.01</value>
</Constant>
</z_location>
</MovingPathPoint>
</objects>
</PathPointSet>
{wrap}
</GeometryPath>
<max_isometric_force>100</max_isometric_force>
<optimal_fiber_length>0.05</optimal_fiber_length>
<tendon_slack_length>0.02</tendon_slack_length>
<pennation_angle_at_optimal>0.1</pennation_angle_at_optimal>
</Millard2012EquilibriumMuscle>
</objects>
</ForceSet>
</Model>
</OpenSimDocument>
"""


def test_reader_conditional_and_moving_points(tmp_path):
    mod = muscle_derivation
    f = tmp_path / "m.osim"
    f.write_text(_SYNTHETIC.format(wrap=""), encoding="utf-8")
    parsed = mod.parse_muscles(f)
    (m,) = parsed["muscles"]
    assert parsed["wrap_objects"] == []
    assert [p["tag"] for p in m["points"]] == ["PathPoint", "ConditionalPathPoint", "MovingPathPoint"]
    assert [p["line"] for p in m["points"]] == [10, 14, 20]
    assert m["lines"]["params"]["max_isometric_force"] == 45
    loc, active = mod.point_location(m["points"][1], {"q": 0.2})
    assert active
    assert not mod.point_location(m["points"][1], {"q": 0.7})[1]
    loc, active = mod.point_location(m["points"][2], {"q": 0.2})
    np.testing.assert_allclose(loc, [0.41, 0.05, -0.01])
    assert active


def test_reader_reports_wrap_objects(tmp_path):
    mod = muscle_derivation
    f = tmp_path / "w.osim"
    wrap = "<PathWrapSet>\n<objects>\n<PathWrap name=\"pw\">\n</PathWrap>\n</objects>\n</PathWrapSet>"
    f.write_text(_SYNTHETIC.format(wrap=wrap), encoding="utf-8")
    assert mod.parse_muscles(f)["wrap_objects"] == [("GeometryPath", "PathWrap", "pw")]
