"""Tests of the thoracolumbar geometry tables (spine_model/model/data/thoracolumbar_*.{csv,yaml}).

The tables are produced by derivation/thoracolumbar_geometry.py from shared/reference_sources
(MyoTorso meshes and inertials registered onto HYOID's T1; see thoracolumbar_provenance.yaml). The
reproduction tests need that folder and are skipped without it; the physics checks only read the
committed tables (together with the cervical landmarks.csv / bodies.csv they join at T1).
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spine_model import REPO
from derivation import thoracolumbar_geometry
import yaml
from numeric_compare import DERIVED_TABLES, assert_files_match

DATA = REPO / "spine_model" / "model" / "data"
DERIVATION = "derivation.thoracolumbar_geometry"
SHARED = REPO.parent / "shared"
MYOTORSO = SHARED / "reference_sources" / "myo_sim_MyoTorso"
HYOID = SHARED / "reference_sources" / "opensim_HYOID_Mortensen2018_neck"
OUTPUTS = ["thoracolumbar_bodies.csv", "thoracolumbar_landmarks.csv", "thoracolumbar_provenance.yaml"]
HAVE_SOURCES = MYOTORSO.is_dir() and HYOID.is_dir()
SKIP_REASON = f"reference sources not available at {MYOTORSO} / {HYOID}"

THORACIC = [f"T{i}" for i in range(2, 13)]
LUMBAR = [f"L{i}" for i in range(1, 6)]
LEVELS = THORACIC + LUMBAR + ["sacrum"]
VERTEBRAE = THORACIC + LUMBAR
CHAIN = ["T1"] + LEVELS  # T1 from the cervical landmarks.csv

FACET_JOINTS = [f"{u}-{l}" for u, l in zip(["T1"] + THORACIC + LUMBAR[:-1], THORACIC + LUMBAR)]
"""T1-T2 ... L4-L5: the joints with facet landmarks (L5-S1 has none: the sacrum mesh has no articular processes)."""
FACET_NAMES = ["facet_superior_left", "facet_superior_right", "facet_superior_normal_left",
               "facet_superior_normal_right", "facet_inferior_left", "facet_inferior_right"]
FACET_GAP_MAX = 4e-3
"""m: largest accepted distance between paired facet centres of the contact-patch joints T2-T3 ... L4-L5 (found
0.2-3.7 mm; the meshes interpenetrate at most levels). T1-T2 pairs landmarks.csv's T1 rows (cervical method)."""
T1_T2_GAP_MAX = 1.6e-2
"""m: T1-T2 bound: landmarks.csv's T1 facet_inferior are not contact-patch centres (14 mm from T2's, like the
cervical pairs C2-C3 ... C7-T1 at 8-13 mm); see provenance facets.T1-T2."""
FACET_BAND = 1.5e-3
"""m: the contact band of the derivation; the upper facet centre may lie at most this far on the -n side of the
lower one (the upper patch lies inside the lower mesh where they interpenetrate)."""
T1_TOLERANCE = 1e-5
"""m: largest accepted mismatch at T1 (registration residual, recomputed T1 landmarks vs landmarks.csv)."""
DISC_MIN, DISC_MAX = 1e-3, 1.5e-2
"""m: accepted range of the end-plate separation (centre of the lower end plate to the upper end-plate line)."""



@pytest.fixture(scope="module")
def bodies() -> pd.DataFrame:
    return pd.read_csv(DATA / "thoracolumbar_bodies.csv").set_index("body")


@pytest.fixture(scope="module")
def landmarks() -> pd.DataFrame:
    return pd.read_csv(DATA / "thoracolumbar_landmarks.csv")


@pytest.fixture(scope="module")
def prov() -> dict:
    return yaml.safe_load((DATA / "thoracolumbar_provenance.yaml").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def lm(landmarks) -> dict:
    """Cervical (landmarks.csv) and thoracolumbar landmarks together, {(body, name): point}."""
    cerv = pd.read_csv(DATA / "landmarks.csv")
    both = pd.concat([cerv, landmarks])
    return {(r.body, r.landmark): np.array([r.x_m, r.y_m, r.z_m]) for r in both.itertuples()}


def _inertia(row) -> np.ndarray:
    return np.array([[row.Ixx_kgm2, row.Ixy_kgm2, row.Ixz_kgm2],
                     [row.Ixy_kgm2, row.Iyy_kgm2, row.Iyz_kgm2],
                     [row.Ixz_kgm2, row.Iyz_kgm2, row.Izz_kgm2]])


def _inclination(lm, level, end) -> float:
    v = lm[(level, f"body_anterior_{end}")] - lm[(level, f"body_posterior_{end}")]
    return float(np.degrees(np.arctan2(v[2], v[0])))


def _upward_normal(lm, level, end) -> np.ndarray:
    v = lm[(level, f"body_anterior_{end}")] - lm[(level, f"body_posterior_{end}")]
    n = np.array([-v[2], 0.0, v[0]]) / np.linalg.norm(v)
    return n if n[2] > 0 else -n


# --------------------------------------------------------------------------------------------
# reproduction (needs ../shared)
# --------------------------------------------------------------------------------------------
@pytest.mark.skipif(not HAVE_SOURCES, reason=SKIP_REASON)
def test_script_reproduces_committed_tables(tmp_path):
    subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(SHARED), "--out", str(tmp_path), "--quiet"],
                   check=True, cwd=REPO, timeout=300)
    for name in OUTPUTS:
        assert_files_match(tmp_path / name, DATA / name, DERIVED_TABLES)


@pytest.mark.skipif(not HAVE_SOURCES, reason=SKIP_REASON)
def test_lumbar_and_sacrum_inertials_equal_source(bodies):
    mod = thoracolumbar_geometry
    myo = mod.load_myotorso(SHARED)
    for level in LUMBAR + ["sacrum"]:
        inertial = myo["bodies"][mod.MYO_BODY[level]]["inertial"]
        assert bodies.loc[level, "mass_kg"] == pytest.approx(inertial["mass"], abs=1e-9), level
        # inertia is rotated, not scaled: same principal moments
        ev = np.linalg.eigvalsh(_inertia(bodies.loc[level]))
        assert np.allclose(ev, np.sort(inertial["diag"]), atol=2e-12), level
    assert myo["bodies"]["torso"]["inertial"]["mass"] == pytest.approx(18.619)


@pytest.mark.skipif(not HAVE_SOURCES, reason=SKIP_REASON)
def test_myotorso_meshes_are_scaled_tlspine_shells():
    """Basis of the similarity registration: MyoTorso's vertebra meshes are tlspine shells x 0.87."""
    mod = thoracolumbar_geometry
    myo = mod.load_myotorso(SHARED)
    shells = mod.hyoid_tlspine_cross_check(SHARED, np.zeros(3))["shells"]
    for level in ["T1", "T7", "L3"]:
        fit = mod.match_shapes(myo["geoms"][mod.MESH_OF[level]]["points"], shells[level][0],
                               start_angles_deg=np.arange(-30.0, 30.1, 5.0))
        assert fit["bijective"] and fit["max"] < T1_TOLERANCE, level
        assert fit["s"] == pytest.approx(1 / 0.87, rel=1e-5), level


# --------------------------------------------------------------------------------------------
# structure
# --------------------------------------------------------------------------------------------
def test_columns_and_rows(bodies, landmarks):
    assert list(pd.read_csv(DATA / "thoracolumbar_bodies.csv").columns) == \
        list(pd.read_csv(DATA / "bodies.csv").columns)
    assert list(landmarks.columns) == list(pd.read_csv(DATA / "landmarks.csv").columns)
    assert list(bodies.index) == LEVELS
    assert not bodies.isna().any().any() and not landmarks.isna().any().any()
    assert not landmarks.duplicated(["body", "landmark"]).any()
    assert set(landmarks.body) == set(LEVELS)


def test_required_landmarks_present(lm):
    names = ["body_anterior_superior", "body_posterior_superior", "endplate_superior_centre",
             "body_anterior_inferior", "body_posterior_inferior", "endplate_inferior_centre",
             "posterior_wall_superior", "spinous_tip", "lamina_superior", "lamina_inferior", "lamina_middle",
             "spinous_superior", "spinous_inferior"]
    for level in VERTEBRAE:
        for name in names:
            assert (level, name) in lm, (level, name)
    for name in ["body_anterior_superior", "body_posterior_superior", "endplate_superior_centre",
                 "endplate_superior_below_L5"]:
        assert ("sacrum", name) in lm


def test_every_row_names_its_source(bodies):
    for level, row in bodies.iterrows():
        for col in ("mass_source", "cg_source", "inertia_source"):
            assert isinstance(row[col], str) and len(row[col]) > 20, (level, col)
        assumed = level in THORACIC
        assert row.mass_source.startswith("ASSUMPTION") == assumed, level
        assert row.inertia_source.startswith("ASSUMPTION") == assumed, level


# --------------------------------------------------------------------------------------------
# inertial data
# --------------------------------------------------------------------------------------------
def test_masses_positive_and_reported(bodies):
    masses = bodies.mass_kg
    print("masses [kg]: " + ", ".join(f"{b} {m:.3f}" for b, m in masses.items()))
    assert (masses > 0).all()
    lumbar = masses[LUMBAR].to_numpy()
    # report, do not force: the source lumbar masses are not monotonic (L3 < L2)
    print("lumbar masses increase caudally at every level:", bool(np.all(np.diff(lumbar) > 0)))
    assert 1.0 < lumbar.min() and lumbar.max() < 3.0
    assert masses["sacrum"] > masses[LUMBAR].max()


def test_thoracic_masses_follow_the_stated_rule(bodies, prov):
    """T2-T12: (torso mass - our T1 mass) split in proportion to the interpolated Pearsall weights."""
    t1 = pd.read_csv(DATA / "bodies.csv").set_index("body").loc["T1", "mass_kg"]
    rule = prov["thoracic_assumption"]
    w = rule["weights_percent"]
    assert w["T1"] == pytest.approx(1.1) and w["L5"] == pytest.approx(2.6)
    for k, level in enumerate([f"T{i}" for i in range(1, 13)] + LUMBAR):
        assert w[level] == pytest.approx(1.1 + 1.5 * k / 16, abs=1e-4)
    m = bodies.loc[THORACIC, "mass_kg"]
    assert m.sum() + t1 == pytest.approx(rule["M_torso_kg"], abs=1e-8)
    ratio = m / pd.Series({lev: w[lev] for lev in THORACIC})
    assert np.allclose(ratio, ratio.iloc[0], rtol=1e-4)


def test_thoracic_cgs_conserve_torso_cg(bodies, prov):
    t1 = pd.read_csv(DATA / "bodies.csv").set_index("body").loc["T1"]
    m = bodies.loc[THORACIC, "mass_kg"].to_numpy()
    c = bodies.loc[THORACIC, ["cg_x_m", "cg_y_m", "cg_z_m"]].to_numpy()
    total = m.sum() + t1.mass_kg
    cg = ((m[:, None] * c).sum(axis=0) + t1.mass_kg * np.array([t1.cg_x_m, t1.cg_y_m, t1.cg_z_m])) / total
    assert np.allclose(cg[[0, 2]], np.array(prov["thoracic_assumption"]["torso_cg_ours_m"])[[0, 2]], atol=2e-5)


def test_inertia_spd_and_triangle_inequality(bodies):
    for level, row in bodies.iterrows():
        inertia = _inertia(row)
        assert np.allclose(inertia, inertia.T)
        a, b, c = np.linalg.eigvalsh(inertia)
        assert a > 0, level
        # the lumbar slices of the source are planar (largest = sum of the others): allow equality
        assert a + b >= c * (1 - 1e-6) and a + c >= b and b + c >= a, level


def test_radii_of_gyration(bodies):
    for level, row in bodies.iterrows():
        rg = np.sqrt(np.linalg.eigvalsh(_inertia(row)) / row.mass_kg)
        limits = (0.005, 0.04) if level in THORACIC else (0.03, 0.15)  # bone-shaped vs trunk slices
        assert np.all((rg >= limits[0]) & (rg <= limits[1])), (level, rg)


def test_left_right_symmetry(bodies, landmarks, lm):
    assert np.all(bodies.cg_y_m == 0.0)
    assert np.all(bodies.Ixy_kgm2 == 0.0) and np.all(bodies.Iyz_kgm2 == 0.0)
    sided = landmarks.landmark.str.endswith(("_left", "_right"))
    assert set(landmarks.landmark[sided]) == set(FACET_NAMES)  # only the facets are paired
    assert np.all(landmarks.y_m[~sided] == 0.0)  # everything else is mid-sagittal
    mirror = np.array([1.0, -1.0, 1.0])
    for body, name in [(b, n) for b, n in zip(landmarks.body, landmarks.landmark) if n.endswith("_left")]:
        left, right = lm[(body, name)], lm[(body, name[:-5] + "_right")]
        assert np.allclose(left, right * mirror, atol=2e-7), (body, name)  # exact mirror images (7 decimals)
        if "_normal_" not in name:  # points: left at y > 0; normals are directions and may point medially
            assert left[1] > 0 > right[1], (body, name)


# --------------------------------------------------------------------------------------------
# geometry along the curve
# --------------------------------------------------------------------------------------------
def test_endplates_ordered_superior_to_inferior(lm):
    seq = []
    for level in CHAIN:
        if level != "sacrum":
            sup, inf = lm[(level, "endplate_superior_centre")], lm[(level, "endplate_inferior_centre")]
            # within a vertebra: inferior end plate below the superior one along its own axis
            assert (inf - sup) @ _upward_normal(lm, level, "superior") < -0.01, level
            seq += [sup, inf]
        else:
            seq.append(lm[("sacrum", "endplate_superior_below_L5")])
    z = np.array([p[2] for p in seq])
    assert np.all(np.diff(z) < 0), "end-plate centres must descend from T1 to S1"


def test_no_overlap_and_disc_gaps(lm):
    """The lower vertebra's superior rims lie below the upper one's inferior end-plate line, and the
    end-plate separation is a plausible disc height, at every level T1-T2 ... L5-S1."""
    for up, lo in zip(CHAIN[:-1], CHAIN[1:]):
        n = _upward_normal(lm, up, "inferior")
        base = lm[(up, "endplate_inferior_centre")]
        for rim in ("body_anterior_superior", "body_posterior_superior"):
            assert (lm[(lo, rim)] - base) @ n < 0, (up, lo, rim)
        lower = lm[(lo, "endplate_superior_below_L5" if lo == "sacrum" else "endplate_superior_centre")]
        gap = -(lower - base) @ n
        print(f"{up}-{lo}: end-plate separation {gap * 1e3:.1f} mm")
        assert DISC_MIN <= gap <= DISC_MAX, (up, lo, gap)


def test_continuity_at_t1(lm, prov):
    reg = prov["registration"]
    assert reg["residual_max_m"] <= T1_TOLERANCE
    assert reg["t1_landmarks_recomputed_vs_landmarks_csv_max_m"] <= T1_TOLERANCE
    assert reg["scale"] == pytest.approx(1 / 0.87, rel=1e-5)
    # the T1-T2 disc lies within the range of the other thoracic discs
    gaps = {}
    for up, lo in zip(CHAIN[:12], CHAIN[1:13]):
        n = _upward_normal(lm, up, "inferior")
        gaps[up] = -(lm[(lo, "endplate_superior_centre")] - lm[(up, "endplate_inferior_centre")]) @ n
    others = [g for k, g in gaps.items() if k != "T1"]
    assert 0.5 * min(others) <= gaps["T1"] <= 2 * max(others)


def test_curve_angles_match_provenance(lm, prov):
    rec = prov["curve"]["this_model_myotorso_pose_deg"]
    kyph = _inclination(lm, "T12", "inferior") - _inclination(lm, "T1", "superior")
    lord = _inclination(lm, "L1", "superior") - _inclination(lm, "sacrum", "superior")
    cerv = _inclination(lm, "C2", "inferior") - _inclination(lm, "C7", "inferior")
    print(f"C2-C7 lordosis {cerv:.1f}, T1-T12 kyphosis {kyph:.1f}, L1-S1 lordosis {lord:.1f} deg")
    assert kyph == pytest.approx(rec["thoracic_kyphosis_T1sup_T12inf_deg"], abs=2e-3)
    assert lord == pytest.approx(rec["lumbar_lordosis_L1sup_S1sup_deg"], abs=2e-3)
    assert cerv == pytest.approx(rec["cervical_lordosis_C2inf_C7inf_deg"], abs=2e-3)
    # the data give an S-shaped spine: cervical and lumbar lordosis, thoracic kyphosis
    assert 0 < cerv < 60 and 0 < kyph < 90 and 0 < lord < 90


def test_posterior_elements(lm):
    for level in VERTEBRAE:
        tip = lm[(level, "spinous_tip")][0]
        assert tip < lm[(level, "lamina_superior")][0] and tip < lm[(level, "lamina_inferior")][0], level
        assert lm[(level, "lamina_superior")][0] < lm[(level, "body_posterior_inferior")][0], level
        for end in ("superior", "inferior"):
            depth = np.linalg.norm(lm[(level, f"body_anterior_{end}")] - lm[(level, f"body_posterior_{end}")])
            assert 0.015 <= depth <= 0.06, (level, end, depth)


# --------------------------------------------------------------------------------------------
# facets (zygapophyseal joints)
# --------------------------------------------------------------------------------------------
def _facet_pair(lm, joint, side):
    upper, lower = joint.split("-")
    return (lm[(upper, f"facet_inferior_{side}")], lm[(lower, f"facet_superior_{side}")],
            lm[(lower, f"facet_superior_normal_{side}")])


def _angles(n) -> tuple[float, float]:
    """(inclination of the facet plane to the transverse plane, angle of its horizontal trace to the coronal
    plane, - when the left superior facet faces medially) [deg], as in the provenance."""
    incl = np.degrees(np.arccos(abs(n[2])))
    trans = np.degrees(np.arctan2(abs(n[1]), abs(n[0])))
    return float(incl), float(trans if n[1] > 0 else -trans)


def test_every_facet_level_has_the_six_rows(lm):
    """T2 ... L4 carry all six facet rows (T1's are in landmarks.csv), L5 only the superior ones (L5-S1 has no
    facets); every joint T1-T2 ... L4-L5 therefore has both centres and the lower normal on both sides."""
    for level in ["T1"] + THORACIC + LUMBAR[:-1]:
        for name in FACET_NAMES:
            assert (level, name) in lm, (level, name)
    for name in FACET_NAMES[:4]:
        assert ("L5", name) in lm
    for joint in FACET_JOINTS:
        for side in ("left", "right"):
            assert all(np.all(np.isfinite(v)) for v in _facet_pair(lm, joint, side)), joint


def test_no_l5_s1_facets(lm, prov):
    assert ("L5", "facet_inferior_left") not in lm and ("sacrum", "facet_superior_left") not in lm
    assert prov["facets"]["L5-S1"]["result"].startswith("not derived")
    # the coarse sacrum mesh stays >= 5 mm below L5's inferior processes: no contact patch
    assert min(prov["facets"]["L5-S1"]["min_signed_distance_L5_to_sacrum_m"].values()) > 5e-3


def test_paired_facet_centres_within_gap_band(lm, prov):
    rec = prov["facets"]["per_joint"]
    for joint in FACET_JOINTS:
        upper_centre, lower_centre, _ = _facet_pair(lm, joint, "left")
        gap = float(np.linalg.norm(upper_centre - lower_centre))
        print(f"{joint}: paired facet centres {gap * 1e3:.2f} mm apart")
        assert gap == pytest.approx(rec[joint]["gap_m"], rel=1e-3), joint  # provenance: 4 significant digits
        assert gap < (T1_T2_GAP_MAX if joint == "T1-T2" else FACET_GAP_MAX), joint


def test_facet_normals_unit_mirrored_and_towards_the_upper_facet(lm, prov):
    rec = prov["facets"]["per_joint"]
    for joint in FACET_JOINTS:
        upper_centre, lower_centre, n = _facet_pair(lm, joint, "left")
        _, _, n_right = _facet_pair(lm, joint, "right")
        assert np.linalg.norm(n) == pytest.approx(1.0, abs=1e-6), joint
        assert np.allclose(n_right, n * np.array([1.0, -1.0, 1.0]), atol=2e-7), joint
        # the superior articular surfaces face posteriorly and upwards at every level
        assert n[0] < 0 and n[2] > 0, joint
        # towards the upper facet: its centre is not behind the lower's surface by more than the contact band
        # (it is slightly behind where the meshes interpenetrate deeply: L3-L4, L4-L5)
        if joint != "T1-T2":
            assert n @ (upper_centre - lower_centre) > -FACET_BAND, joint
        # along +n the signed distance to the lower mesh grows and that to the upper mesh falls (derivation)
        for side in ("left", "right"):
            s = rec[joint]["sides"][side]
            assert s["lower_departure_rate_along_normal"] > 0.3, (joint, side)
            assert s["upper_approach_rate_along_normal"] > 0.3, (joint, side)


def test_facets_posterior_of_the_body_and_lateral(lm):
    for level in ["T1"] + THORACIC + LUMBAR:
        rims = min(lm[(level, "body_posterior_superior")][0], lm[(level, "body_posterior_inferior")][0])
        for name in ("facet_superior", "facet_inferior"):
            if (level, f"{name}_left") not in lm:
                continue
            c = lm[(level, f"{name}_left")]
            assert c[0] < rims - 3e-3, (level, name)  # behind the vertebral body
            assert c[0] > lm[(level, "spinous_tip")][0], (level, name)  # in front of the spinous tip
            assert 5e-3 < c[1] < 3e-2, (level, name)  # lateral of the mid-plane


def test_facet_angles_match_provenance_and_trend(lm, prov):
    """Angles of the lower superior facets (reported, see provenance facets.textbook_comparison). The meshes do
    not give the textbook thoracic orientation (about 60 deg to the transverse plane, 20 deg to the coronal,
    facing posterolaterally): here the thoracic superior facets face posteromedially. Asserted is only the
    anatomical trend: the lumbar facets are steeper and closer to the sagittal plane than the upper thoracic
    ones, and they face medially."""
    rec = prov["facets"]["per_joint"]
    angles = {}
    for joint in FACET_JOINTS:
        _, _, n = _facet_pair(lm, joint, "left")
        angles[joint] = _angles(n)
        print(f"{joint}: {angles[joint][0]:5.1f} deg to the transverse plane, {angles[joint][1]:6.1f} deg to the "
              f"coronal plane ({rec[joint]['faces']})")
        assert angles[joint][0] == pytest.approx(rec[joint]["inclination_from_transverse_deg"], abs=1e-2)
        assert angles[joint][1] == pytest.approx(rec[joint]["transverse_from_coronal_deg"], abs=1e-2)
    thoracic = [angles[j] for j in FACET_JOINTS[:8]]  # T1-T2 ... T8-T9
    lumbar = [angles[j] for j in FACET_JOINTS[11:]]  # T12-L1 ... L4-L5
    assert np.mean([a[0] for a in lumbar]) > np.mean([a[0] for a in thoracic]) + 10
    assert np.mean([abs(a[1]) for a in lumbar]) > np.mean([abs(a[1]) for a in thoracic]) + 5
    assert all(a[1] < -45 for a in lumbar)  # medial-facing, nearer sagittal than coronal


def test_contact_patch_on_two_boxes():
    """facet_contact_patches on a known geometry: two boxes per side, 1 mm apart (lower top face z = 0, upper
    bottom face z = 1 mm): the lower normal is +z, the centres sit over the face centres, the gap is 1 mm +
    the band's side strips."""
    mod = thoracolumbar_geometry

    def box(lo, hi):
        x = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [hi[0], hi[1], lo[2]], [lo[0], hi[1], lo[2]],
                      [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]], [hi[0], hi[1], hi[2]], [lo[0], hi[1], hi[2]]])
        t = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                      [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
        return x, t

    def pair(z0, z1):
        (a, ta), (b, tb) = box([-0.05, 0.005, z0], [-0.03, 0.025, z1]), box([-0.05, -0.025, z0], [-0.03, -0.005, z1])
        return np.vstack([a, b]), np.vstack([ta, tb + len(a)])

    lower, upper = pair(-0.02, 0.0), pair(0.001, 0.02)
    assert mod.dg.mesh_inertia(*lower)[0] > 0 and mod.dg.mesh_inertia(*upper)[0] > 0  # outward oriented
    f = mod.facet_contact_patches(upper, lower, x_limit=0.0)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        r = f[side]
        assert np.allclose(r["normal"], [0.0, 0.0, 1.0], atol=1e-9), side
        assert r["lower"]["min_signed_distance_m"] == pytest.approx(1e-3, abs=1e-9)
        for centre in (r["superior"], r["inferior"]):
            assert np.allclose(centre[:2], [-0.04, sign * 0.015], atol=5e-4), side
        assert 1e-3 < r["inferior"][2] - r["superior"][2] < 1e-3 + 2 * mod.FACET_BAND


@pytest.mark.skipif(not HAVE_SOURCES, reason=SKIP_REASON)
def test_signed_distance_against_winding_number_and_dense_samples():
    """The derivation's exact distance and ray-parity inside test against independent references on two
    interpenetrating MyoTorso meshes (L3 samples vs the L4 mesh)."""
    from scipy.spatial import cKDTree

    mod = thoracolumbar_geometry
    geoms = mod.load_myotorso(SHARED)["geoms"]
    upper, lower = geoms[mod.MESH_OF["L3"]], geoms[mod.MESH_OF["L4"]]
    p = mod.dg.sample_surface(upper["points"], upper["tris"], 1e-3)[0][::7]
    sd = mod.signed_distance(p, lower["points"], lower["tris"])
    inside = mod.winding_number(p, lower["points"], lower["tris"]) > 0.5
    assert inside.sum() > 50 and np.array_equal(sd < 0, inside)
    dense = mod.dg.sample_surface(lower["points"], lower["tris"], 1e-4)[0]
    approx, _ = cKDTree(dense).query(p)
    assert np.all(np.abs(sd) <= approx + 1e-12) and np.all(approx - np.abs(sd) < 1e-4)

