"""Tests of the HYOID-derived geometry tables (spine_model/model/data/{bodies,landmarks,joints}.csv).

The tables are produced by derivation/geometry.py from shared/reference_sources (see
spine_model/model/data/geometry_provenance.yaml). The reproduction test needs that folder and is skipped
without it; every other test only reads the committed tables (plus small synthetic meshes).
"""
from __future__ import annotations

import base64
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spine_model import REPO
from derivation import geometry
from numeric_compare import DERIVED_TABLES, assert_files_match

DATA = REPO / "spine_model" / "model" / "data"
DERIVATION = "derivation.geometry"
SHARED = REPO.parent / "shared"
HYOID = SHARED / "reference_sources" / "opensim_HYOID_Mortensen2018_neck"
OUTPUTS = ["bodies.csv", "landmarks.csv", "joints.csv", "geometry_provenance.yaml"]

CERVICAL = ["C1", "C2", "C3", "C4", "C5", "C6", "C7"]
SUBAXIAL = ["C2", "C3", "C4", "C5", "C6", "C7", "T1"]
MID_SAGITTAL = ["endplate_superior_centre", "endplate_inferior_centre", "dens_tip", "body_anterior_superior",
                "body_anterior_inferior", "body_posterior_superior", "body_posterior_inferior", "lamina_superior",
                "lamina_inferior", "spinous_superior", "spinous_inferior", "spinous_tip", "anterior_arch",
                "posterior_arch", "posterior_tubercle", "occipital_condyle_centre", "basion", "opisthion"]




@pytest.fixture(scope="module")
def bodies() -> pd.DataFrame:
    return pd.read_csv(DATA / "bodies.csv").set_index("body")


@pytest.fixture(scope="module")
def landmarks() -> pd.DataFrame:
    return pd.read_csv(DATA / "landmarks.csv")


@pytest.fixture(scope="module")
def lm(landmarks) -> dict:
    return {(r.body, r.landmark): np.array([r.x_m, r.y_m, r.z_m]) for r in landmarks.itertuples()}


@pytest.fixture(scope="module")
def joints() -> pd.DataFrame:
    return pd.read_csv(DATA / "joints.csv")


def _inertia(row) -> np.ndarray:
    return np.array([[row.Ixx_kgm2, row.Ixy_kgm2, row.Ixz_kgm2],
                     [row.Ixy_kgm2, row.Iyy_kgm2, row.Iyz_kgm2],
                     [row.Ixz_kgm2, row.Iyz_kgm2, row.Izz_kgm2]])


# --------------------------------------------------------------------------------------------
# reproduction
# --------------------------------------------------------------------------------------------
@pytest.mark.skipif(not HYOID.is_dir(), reason=f"HYOID reference sources not available at {HYOID}")
def test_script_reproduces_committed_tables(tmp_path):
    subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(SHARED), "--out", str(tmp_path), "--quiet"],
                   check=True, cwd=REPO, timeout=300)
    for name in OUTPUTS:
        assert_files_match(tmp_path / name, DATA / name, DERIVED_TABLES)


# --------------------------------------------------------------------------------------------
# table structure
# --------------------------------------------------------------------------------------------
def test_columns_and_rows(bodies, landmarks, joints):
    assert list(pd.read_csv(DATA / "bodies.csv").columns) == [
        "body", "mass_kg", "cg_x_m", "cg_y_m", "cg_z_m", "Ixx_kgm2", "Iyy_kgm2", "Izz_kgm2", "Ixy_kgm2",
        "Ixz_kgm2", "Iyz_kgm2", "mass_source", "cg_source", "inertia_source"]
    assert list(bodies.index) == ["C0"] + CERVICAL + ["T1"]
    assert list(landmarks.columns) == ["body", "landmark", "x_m", "y_m", "z_m", "method"]
    assert list(joints.columns) == ["level", "upper", "lower", "x_m", "y_m", "z_m", "source"]
    assert list(joints.level) == ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"]
    assert not bodies.isna().any().any() and not landmarks.isna().any().any() and not joints.isna().any().any()
    assert not landmarks.duplicated(["body", "landmark"]).any()


def test_required_landmarks_present(lm):
    common = ["endplate_inferior_centre", "body_anterior_inferior", "body_posterior_inferior", "lamina_superior",
              "lamina_inferior", "spinous_superior", "spinous_inferior", "spinous_tip", "facet_superior_left",
              "facet_superior_right", "facet_inferior_left", "facet_inferior_right"]
    superior = ["endplate_superior_centre", "body_anterior_superior", "body_posterior_superior"]
    for level in SUBAXIAL:
        for name in common + (["dens_tip"] if level == "C2" else superior):
            assert (level, name) in lm, (level, name)
    assert ("C2", "endplate_superior_centre") not in lm
    for name in ["anterior_arch", "posterior_arch", "posterior_tubercle", "facet_superior_left",
                 "facet_superior_right", "facet_inferior_left", "facet_inferior_right"]:
        assert ("C1", name) in lm
    for name in ["occipital_condyle_left", "occipital_condyle_right", "occipital_condyle_centre", "basion",
                 "opisthion"]:
        assert ("C0", name) in lm


def test_origin_is_t1_superior_endplate_centre(lm):
    assert np.array_equal(lm[("T1", "endplate_superior_centre")], np.zeros(3))


# --------------------------------------------------------------------------------------------
# inertial data
# --------------------------------------------------------------------------------------------
def test_masses_match_hyoid(bodies):
    assert bodies.loc["C0", "mass_kg"] == pytest.approx(4.3, abs=1e-9)
    for level in CERVICAL:  # HYOID: 0.4198 (C3) ... 0.5876 (C2), i.e. 0.42-0.59 kg at 2 decimals
        assert 0.415 <= bodies.loc[level, "mass_kg"] <= 0.595, level
    assert 0.1 < bodies.loc["T1", "mass_kg"] < 2.0


@pytest.mark.skipif(not HYOID.is_dir(), reason=f"HYOID reference sources not available at {HYOID}")
def test_masses_equal_osim_values(bodies):
    mod = geometry
    model = mod.parse_osim(HYOID / mod.OSIM_NAME)
    for label, body, _ in mod.BODY_MAP:
        if label != "T1":
            assert bodies.loc[label, "mass_kg"] == pytest.approx(model["bodies"][body]["mass"], abs=1e-9)
    assert model["bodies"]["jaw"]["mass"] == 0.0


def test_inertia_spd_and_triangle_inequality(bodies):
    for label, row in bodies.iterrows():
        inertia = _inertia(row)
        assert np.allclose(inertia, inertia.T)
        ev = np.linalg.eigvalsh(inertia)
        assert ev.min() > 0, label
        a, b, c = ev
        assert a + b >= c * (1 - 1e-9) and a + c >= b and b + c >= a, label


def test_radii_of_gyration(bodies):
    for level in CERVICAL:
        rg = np.sqrt(np.linalg.eigvalsh(_inertia(bodies.loc[level])) / bodies.loc[level, "mass_kg"])
        assert np.all((rg >= 0.01) & (rg <= 0.05)), (level, rg)
    rg_head = np.sqrt(np.linalg.eigvalsh(_inertia(bodies.loc["C0"])) / bodies.loc["C0", "mass_kg"])
    assert np.all((rg_head > 0.05) & (rg_head < 0.09))


def test_cg_order_and_midsagittal(bodies):
    z = bodies.cg_z_m.to_numpy()
    assert np.all(np.diff(z) < 0), "CG z must decrease from C0 down to T1"
    assert np.all(np.abs(bodies.cg_y_m) < 2e-3)


# --------------------------------------------------------------------------------------------
# anatomy plausibility
# --------------------------------------------------------------------------------------------
def test_vertebral_body_depth(lm):
    for level in ["C3", "C4", "C5", "C6", "C7"]:
        for end in ("superior", "inferior"):
            depth = lm[(level, f"body_anterior_{end}")][0] - lm[(level, f"body_posterior_{end}")][0]
            assert 0.010 <= depth <= 0.025, (level, end, depth)


def test_disc_heights(lm):
    for upper, lower in zip(SUBAXIAL[:-1], SUBAXIAL[1:]):
        h = lm[(upper, "endplate_inferior_centre")][2] - lm[(lower, "endplate_superior_centre")][2]
        assert 0.002 <= h <= 0.010, (upper, lower, h)


def test_endplate_centres_increase_upwards(lm):
    z = []
    for level in reversed(SUBAXIAL):  # T1 ... C2
        z.append(lm[(level, "endplate_inferior_centre")][2])
        if level != "C2":
            z.append(lm[(level, "endplate_superior_centre")][2])
    assert np.all(np.diff(z) > 0)
    assert lm[("C2", "dens_tip")][2] > lm[("C2", "endplate_inferior_centre")][2] + 0.015


def test_spinous_tip_posterior_of_lamina(lm):
    for level in SUBAXIAL:
        tip = lm[(level, "spinous_tip")][0]
        assert tip < lm[(level, "lamina_superior")][0] and tip < lm[(level, "lamina_inferior")][0], level
        assert lm[(level, "spinous_superior")][2] > lm[(level, "spinous_inferior")][2], level
        assert lm[(level, "lamina_superior")][0] < lm[(level, "body_posterior_inferior")][0], level
    assert lm[("C1", "posterior_tubercle")][0] < lm[("C1", "posterior_arch")][0] < lm[("C1", "anterior_arch")][0]
    assert lm[("C0", "opisthion")][0] < lm[("C0", "basion")][0]


def test_left_right_mirror(landmarks, lm):
    lefts = [n for n in landmarks.landmark.unique() if n.endswith("_left")]
    assert lefts
    for body, name in lm:
        if name.endswith("_left"):
            left, right = lm[(body, name)], lm[(body, name[:-5] + "_right")]
            if "_normal_" not in name:  # a direction may point medially (T1 superior facets do)
                assert left[1] > 0 > right[1], (body, name)
            assert np.linalg.norm(left - right * np.array([1, -1, 1])) < 2e-3, (body, name)


def test_facets_superior_above_inferior(lm):
    for level in ["C1"] + SUBAXIAL:
        for side in ("left", "right"):
            assert lm[(level, f"facet_superior_{side}")][2] > lm[(level, f"facet_inferior_{side}")][2], level
            assert 0.008 < abs(lm[(level, f"facet_superior_{side}")][1]) < 0.03, level


def test_midsagittal_y(landmarks):
    mid = landmarks[landmarks.landmark.isin(MID_SAGITTAL)]
    assert len(mid) > 50
    assert np.all(np.abs(mid.y_m) < 2e-3)


def lordosis_deg(lm) -> float:
    """C2-C7 lordosis = angle between the C2 and the C7 inferior end-plate lines (anterior-inferior
    minus posterior-inferior rim) in the sagittal plane, positive when C2 is extended relative to C7."""
    def inclination(level):
        v = lm[(level, "body_anterior_inferior")] - lm[(level, "body_posterior_inferior")]
        return np.degrees(np.arctan2(v[2], v[0]))

    return float(inclination("C2") - inclination("C7"))


def test_cervical_lordosis(lm):
    angle = lordosis_deg(lm)
    print(f"C2-C7 lordosis (inferior end-plate lines): {angle:.1f} deg")
    assert 0.0 <= angle <= 45.0


def test_joint_centres(joints, lm):
    assert np.all(np.diff(joints.z_m.to_numpy()) < 0)
    assert np.all(np.abs(joints.y_m) < 1e-6)
    # HYOID places the subaxial joint centres (instantaneous axes of rotation) in the lower vertebral
    # body or the disc: between the lower vertebra's inferior and the upper vertebra's inferior end plate,
    # and within the anterior-posterior extent of the lower vertebral body
    for row in joints.itertuples():
        if row.upper in SUBAXIAL and row.lower in SUBAXIAL:
            z_lo = lm[(row.lower, "endplate_inferior_centre")][2]
            z_hi = lm[(row.upper, "endplate_inferior_centre")][2]
            assert z_lo < row.z_m < z_hi, row.level
            x_post = min(lm[(row.lower, "body_posterior_superior")][0], lm[(row.lower, "body_posterior_inferior")][0])
            x_ant = max(lm[(row.lower, "body_anterior_superior")][0], lm[(row.lower, "body_anterior_inferior")][0])
            assert x_post - 0.003 < row.x_m < x_ant, row.level
    c01, c12 = joints.set_index("level").loc["C0-C1"], joints.set_index("level").loc["C1-C2"]
    assert lm[("C1", "facet_inferior_left")][2] < c01.z_m < lm[("C0", "occipital_condyle_left")][2]
    assert lm[("C2", "endplate_inferior_centre")][2] < c12.z_m < lm[("C2", "dens_tip")][2]


# --------------------------------------------------------------------------------------------
# helpers of the derivation script on synthetic data
# --------------------------------------------------------------------------------------------
def _box_mesh(a, b, c):
    pts = np.array([[x, y, z] for x in (0, a) for y in (0, b) for z in (0, c)], dtype=float)
    quads = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    return pts, quads


def test_mesh_inertia_of_box():
    mod = geometry
    a, b, c = 0.03, 0.02, 0.01
    pts, quads = _box_mesh(a, b, c)
    tris = mod.triangulate({"polys": [np.array(q) for q in quads], "strips": []})
    assert mod.check_closed(tris) == {"edges": 18, "open_or_nonmanifold_edges": 0, "orientation_defects": 0}
    vol, cen, inertia = mod.mesh_inertia(pts + 0.1, tris)
    assert vol == pytest.approx(a * b * c, rel=1e-12)
    assert np.allclose(cen, [0.1 + a / 2, 0.1 + b / 2, 0.1 + c / 2], atol=1e-15)
    expected = vol / 12 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])
    assert np.allclose(inertia, expected, rtol=1e-10, atol=1e-20)


def _vtp_text(pts, quads, fmt):
    conn = np.concatenate(quads).astype("<i4")
    offs = np.cumsum([len(q) for q in quads]).astype("<i4")

    def arr(values, vtk_type, ncomp=None, name=None):
        nc = (f' NumberOfComponents="{ncomp}"' if ncomp else "") + (f' Name="{name}"' if name else "")
        if fmt == "ascii":
            body = " ".join(str(v) for v in np.ravel(values))
            return f'<DataArray type="{vtk_type}"{nc} format="ascii">{body}</DataArray>'
        raw = np.ascontiguousarray(values).tobytes()
        if fmt == "binary":
            enc = base64.b64encode(np.array([len(raw)], "<u4").tobytes() + raw).decode()
        else:  # zlib, header and data encoded separately as VTK does
            comp = zlib.compress(raw)
            head = np.array([1, len(raw), len(raw), len(comp)], "<u4").tobytes()
            enc = base64.b64encode(head).decode() + base64.b64encode(comp).decode()
        return f'<DataArray type="{vtk_type}"{nc} format="binary">{enc}</DataArray>'

    compressor = ' compressor="vtkZLibDataCompressor"' if fmt == "zlib" else ""
    return (f'<?xml version="1.0"?><VTKFile type="PolyData" version="0.1" byte_order="LittleEndian"{compressor}>'
            f'<PolyData><Piece NumberOfPoints="{len(pts)}" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" '
            f'NumberOfPolys="{len(quads)}"><Points>{arr(pts.astype("<f4"), "Float32", 3)}</Points><Polys>'
            f'{arr(conn, "Int32", name="connectivity")}{arr(offs, "Int32", name="offsets")}'
            f"</Polys></Piece></PolyData></VTKFile>")


@pytest.mark.parametrize("fmt", ["ascii", "binary", "zlib"])
def test_read_vtp_formats(tmp_path, fmt):
    mod = geometry
    pts, quads = _box_mesh(0.03, 0.02, 0.01)
    path = tmp_path / f"box_{fmt}.vtp"
    path.write_text(_vtp_text(pts, quads, fmt))
    mesh = mod.read_vtp(path)
    assert np.allclose(mesh["points"], pts.astype(np.float32))
    assert [list(p) for p in mesh["polys"]] == quads
    vol, _, _ = mod.mesh_inertia(mesh["points"], mod.triangulate(mesh))
    assert vol == pytest.approx(0.03 * 0.02 * 0.01, rel=1e-6)


def test_plane_section_of_box():
    mod = geometry
    pts, quads = _box_mesh(0.03, 0.02, 0.01)
    tris = mod.triangulate({"polys": [np.array(q) for q in quads], "strips": []})
    loops = mod.plane_section(pts, tris, 1, 0.01)
    assert len(loops) == 1 and loops[0][1]
    loop = loops[0][0]
    assert np.allclose(loop[:, 1], 0.01)
    assert mod.polygon_centroid_xz(loop) == pytest.approx([0.015, 0.01, 0.005])
