"""Tests of the thoracolumbar muscle set (spine_model/model/data/thoracolumbar_muscles.csv,
thoracolumbar_muscle_paths.csv, thoracolumbar_muscle_provenance.yaml).

The tables are produced by derivation/thoracolumbar_muscles.py from the MyoTorso MJCF in
shared/reference_sources (erector spinae and multifidus, registered like the thoracolumbar geometry;
see the provenance). The reproduction and source-comparison tests need that folder and are skipped
without it; the physics and consistency checks read only the committed tables (with bodies.csv,
landmarks.csv and the thoracolumbar geometry tables they refer to).
"""
from __future__ import annotations

import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import yaml

from spine_model import REPO
from spine_model.mbs.musculature import muscle_parameters, muscle_path_points
from spine_model.laws.muscle import muscle_force
from spine_model.laws.muscle_paths import path_length
from numeric_compare import DERIVED_TABLES, assert_files_match

DATA = REPO / "spine_model" / "model" / "data"
DERIVATION = "derivation.thoracolumbar_muscles"
SHARED = REPO.parent / "shared"
MYOTORSO = SHARED / "reference_sources" / "myo_sim_MyoTorso"
HYOID = SHARED / "reference_sources" / "opensim_HYOID_Mortensen2018_neck"
ASSETS = MYOTORSO / "torso" / "assets" / "myotorso_assets.xml"
OUTPUTS = ["thoracolumbar_muscles.csv", "thoracolumbar_muscle_paths.csv", "thoracolumbar_muscle_provenance.yaml"]
HAVE_SOURCES = MYOTORSO.is_dir() and HYOID.is_dir()
needs_shared = pytest.mark.skipif(not HAVE_SOURCES, reason=f"reference sources not available at {MYOTORSO} / {HYOID}")
MIRROR = np.diag([1.0, -1.0, 1.0])

GROUP_OF_PREFIX = {"IL": "iliocostalis", "LTpT": "longissimus", "LTpL": "longissimus", "MF": "multifidus"}
THORACIC = [f"T{i}" for i in range(1, 13)]
LUMBAR = [f"L{i}" for i in range(1, 6)]
BODIES = THORACIC + LUMBAR + ["sacrum"]
CHAIN = ["sacrum"] + LUMBAR[::-1] + THORACIC[::-1]  # inferior to superior

MAX_CENTRE_DISTANCE = {"vertebra": 0.09, "sacrum": 0.14}
"""m: largest distance of a path point from the vertebral body centre of its body. Vertebrae: rib-angle
attachments of the iliocostalis lie about 5 cm lateral and 4-5 cm posterior of the body centre (7-8 cm);
sacrum: origins on the sacral dorsum down to S4 and on the posterior iliac crest (up to 14 cm from the
S1 end-plate centre)."""
MAX_CG_DISTANCE = 0.21
"""m: largest distance from the body CG (the lumbar / sacrum CGs are trunk-slice CGs 3-12 cm anterior of
the bone, the thoracic ones include the rib cage)."""
MIN_POSTERIOR_OFFSET = 0.01
"""m: every point lies at least this far posterior (-x) of its body's vertebral body centre."""
LENGTH_TOL = 2e-7  # m, rounding of the tables (1e-7 m)


@pytest.fixture(scope="module")
def muscles() -> pd.DataFrame:
    return pd.read_csv(DATA / "thoracolumbar_muscles.csv", dtype={"included": str, "note": str,
                                                                  "function_groups": str}, keep_default_na=False)


@pytest.fixture(scope="module")
def paths() -> pd.DataFrame:
    return pd.read_csv(DATA / "thoracolumbar_muscle_paths.csv")


@pytest.fixture(scope="module")
def provenance() -> dict:
    return yaml.safe_load((DATA / "thoracolumbar_muscle_provenance.yaml").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def bodies() -> pd.DataFrame:
    b = pd.concat([pd.read_csv(DATA / "bodies.csv"), pd.read_csv(DATA / "thoracolumbar_bodies.csv")])
    return b.drop_duplicates("body").set_index("body")


@pytest.fixture(scope="module")
def lm() -> dict:
    both = pd.concat([pd.read_csv(DATA / "landmarks.csv"), pd.read_csv(DATA / "thoracolumbar_landmarks.csv")])
    return {(r.body, r.landmark): np.array([r.x_m, r.y_m, r.z_m]) for r in both.itertuples()}


@pytest.fixture(scope="module")
def centres(lm) -> dict:
    """Vertebral body centre (midpoint of the end-plate centres); sacrum: S1 end plate below L5."""
    out = {b: 0.5 * (lm[(b, "endplate_superior_centre")] + lm[(b, "endplate_inferior_centre")])
           for b in THORACIC + LUMBAR}
    out["sacrum"] = lm[("sacrum", "endplate_superior_below_L5")]
    return out


# --------------------------------------------------------------------------------------------
# reproduction and comparison with the MJCF (needs ../shared)
# --------------------------------------------------------------------------------------------
@needs_shared
def test_script_reproduces_committed_files(tmp_path):
    subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(SHARED), "--out", str(tmp_path), "--quiet"],
                   check=True, cwd=REPO, timeout=300)
    for name in OUTPUTS:
        assert_files_match(tmp_path / name, DATA / name, DERIVED_TABLES)


@needs_shared
def test_muscles_and_sites_match_mjcf(muscles, paths, provenance):
    root = ET.parse(ASSETS).getroot()
    acts = [g for g in root.find("actuator").iter("general") if re.match(r"^(IL|LTpT|LTpL|MF)_", g.get("name") or "")]
    assert [g.get("name") for g in acts] == list(muscles.name)
    tendons = {t.get("name"): t for t in root.iter("spatial")}
    for g in acts:
        sites = [s.get("site") for s in tendons[g.get("tendon")].findall("site")]
        assert list(paths[paths.muscle == g.get("name")].sort_values("point_index").osim_point_name) == sites
    # raw values quoted in the provenance are those of the file
    for g in acts:
        base, tag = g.get("name")[:-2], g.get("name")[-1]
        rec = provenance["parameters"]["per_pair"][base][tag]
        gp = [float(v) for v in g.get("gainprm").split()]
        assert rec["force_N"] == gp[2] and rec["range"] == gp[:2]
        assert rec["lengthrange_m"] == [float(v) for v in g.get("lengthrange").split()]
    # F_max totals per group: source sums from the file
    for group, d in provenance["summary"]["groups"].items():
        src = sum(float(g.get("gainprm").split()[2]) for g in acts
                  if GROUP_OF_PREFIX[g.get("name").split("_")[0]] == group)
        assert d["F_max_total_source_N"] == pytest.approx(src, abs=1e-6), group


def test_excluded_muscle_families_written_nowhere():
    for name in OUTPUTS:
        text = (DATA / name).read_text(encoding="utf-8")
        assert not re.search(r"\b(Ps|QL|EO\d|IO\d|rect_abd)_", text), f"{name} mentions an out-of-scope muscle"


# --------------------------------------------------------------------------------------------
# table layout
# --------------------------------------------------------------------------------------------
def test_columns_same_as_neck_tables(muscles, paths):
    assert list(muscles.columns) == list(pd.read_csv(DATA / "muscles.csv", nrows=0).columns)
    assert list(paths.columns) == list(pd.read_csv(DATA / "muscle_paths.csv", nrows=0).columns)


def test_groups_names_and_counts(muscles, paths, provenance):
    prefix = muscles.name.str.extract(r"^(IL|LTpT|LTpL|MF)_")[0]
    assert prefix.notna().all()
    assert (prefix.map(GROUP_OF_PREFIX) == muscles.group).all()
    s = provenance["summary"]
    assert len(muscles) == s["n_muscles"] == 126
    assert (muscles.included == "true").sum() == s["n_included"]
    for group, d in s["groups"].items():
        g = muscles[muscles.group == group]
        assert len(g) == d["n_muscles"] and (g.included == "true").sum() == d["n_included"], group
    assert len(paths) == muscles.n_points.sum() == s["n_path_points"]
    for row in muscles.itertuples():
        p = paths[paths.muscle == row.name]
        assert list(p.point_index) == list(range(row.n_points)), row.name


def test_every_body_exists(paths, bodies):
    assert set(paths.body) <= set(BODIES)
    assert set(paths.body) <= set(bodies.index)
    mjcf = {"sacrum": "sacrum", **{f"lumbar{i}": f"L{i}" for i in range(1, 6)}}
    for r in paths.itertuples():
        if r.osim_body == "torso":
            assert r.body in THORACIC, r
        else:
            assert mjcf[r.osim_body] == r.body, r
    assert set(paths.kind) == {"fixed"}


def test_every_row_names_its_source(muscles, paths):
    assert muscles.source.str.contains(r"myotorso_assets\.xml lines \d+-\d+ .* l\. \d+").all()
    assert paths.source.str.contains(r"^myotorso_chain\.xml l\. \d+: site ").all()
    assert paths.source.str.contains("body: ").all()


# --------------------------------------------------------------------------------------------
# symmetry
# --------------------------------------------------------------------------------------------
def test_left_right_mirror_symmetry(muscles, paths):
    by_name = muscles.set_index("name")
    for row in muscles.itertuples():
        other = by_name.loc[row.mirror_of]
        assert other.mirror_of == row.name
        assert {row.side, other.side} == {"left", "right"}
        a, b = muscle_path_points(paths, row.name), muscle_path_points(paths, row.mirror_of)
        assert np.allclose(a, b @ MIRROR, atol=1e-12), row.name
        assert list(paths[paths.muscle == row.name].body) == list(paths[paths.muscle == row.mirror_of].body)
        for col in ("max_isometric_force_N", "optimal_fibre_length_m", "tendon_slack_length_m",
                    "pennation_at_optimal_rad", "mtu_length_rest_m", "passive_force_rest_N"):
            assert getattr(row, col) == other[col], (row.name, col)
        assert (a[:, 1].mean() > 0) == (row.side == "left"), row.name


def test_asymmetry_and_source_sign_errors_reported(paths, provenance):
    sym = provenance["symmetry"]
    assert 0 < sym["worst_point_asymmetry_m"] < 2e-3, "MyoTorso left/right sites should mirror within 2 mm"
    assert sym["worst_point_asymmetry_m"] == max(sym["per_pair_max_point_asymmetry_m"].values())
    # the source's LTpT_T12_l sites are copies of the right ones (z not negated): repaired, on the left now
    errors = sym["source_sign_errors"]
    assert {e["muscle"] for e in errors} == {"LTpT_T12_l"} and len(errors) == 5
    assert (muscle_path_points(paths, "LTpT_T12_l")[:, 1] > 0.015).all()


# --------------------------------------------------------------------------------------------
# geometry and physics
# --------------------------------------------------------------------------------------------
def test_points_lie_near_their_body(paths, bodies, centres):
    for r in paths.itertuples():
        p = np.array([r.x_m, r.y_m, r.z_m])
        d = np.linalg.norm(p - centres[r.body])
        limit = MAX_CENTRE_DISTANCE["sacrum" if r.body == "sacrum" else "vertebra"]
        assert d < limit, f"{r.muscle}[{r.point_index}] {d:.3f} m from the centre of {r.body}"
        cg = bodies.loc[r.body, ["cg_x_m", "cg_y_m", "cg_z_m"]].to_numpy(float)
        assert np.linalg.norm(p - cg) < MAX_CG_DISTANCE, f"{r.muscle}[{r.point_index}] far from the CG of {r.body}"


def test_thoracic_assignment_follows_the_stated_rule(paths, centres):
    thor = np.array([centres[t] for t in THORACIC])
    for r in paths[paths.osim_body == "torso"].itertuples():
        p = np.array([r.x_m, r.y_m, r.z_m])
        nearest = THORACIC[int(np.argmin(np.linalg.norm(thor - p, axis=1)))]
        if "via point" in r.source:
            assert r.body == nearest, r.muscle
        elif "named in the muscle name" in r.source:
            n = int(re.match(r"^(?:IL|LTpT)_[RT](\d+)_[rl]$", r.muscle).group(1))
            assert r.body == f"T{n}", r.muscle
            assert abs(THORACIC.index(r.body) - THORACIC.index(nearest)) <= 1, r.muscle
        else:
            assert r.body == nearest, r.muscle


MF_CRANIAL_TO_LANDMARK = 0.021
"""m: the cranial end of every multifidus fascicle lies this close to a spinous-process / lamina landmark
of its vertebra (thoracolumbar_landmarks.csv; the sites are 3-8 mm lateral of the mid-plane and the
landmarks are mid-sagittal section points)."""


def test_cranial_ends_sit_on_the_named_vertebra(paths, lm):
    """IL_Ln, LTpL_Ln and MF_mn* end on Ln (the level of their name); the multifidus' cranial ends lie at
    the spinous process / lamina landmarks of that vertebra (sites and landmarks are derived independently,
    from the MJCF sites and from the registered meshes)."""
    posterior = ["lamina_superior", "lamina_middle", "lamina_inferior", "spinous_tip", "spinous_superior",
                 "spinous_inferior"]
    for name, g in paths.groupby("muscle"):
        m = re.match(r"^(?:IL|LTpL)_L(\d)_[rl]$", name) or re.match(r"^MF_m(\d)", name)
        if not m:
            continue
        top = g.loc[g.z_m.idxmax()]
        assert top.body == f"L{m.group(1)}", name
        if name.startswith("MF_"):
            q = top[["x_m", "y_m", "z_m"]].to_numpy(float)
            d = min(np.linalg.norm(q - lm[(top.body, k)]) for k in posterior)
            assert d < MF_CRANIAL_TO_LANDMARK, f"{name}: cranial end {d * 1e3:.1f} mm from the posterior landmarks"


def test_rule_counts_match_paths(paths, provenance):
    counts = provenance["body_assignment"]["rule_counts"]
    assert counts["mjcf_body"] == int((paths.osim_body != "torso").sum())
    assert counts["named_level"] == int(paths.source.str.contains("named in the muscle name").sum())
    assert counts["nearest"] == int(paths.source.str.contains("nearest thoracic vertebral body centre").sum())
    assert sum(counts.values()) == len(paths)


def test_extensors_lie_posterior_of_the_vertebral_bodies(paths, centres):
    for r in paths.itertuples():
        assert r.x_m < centres[r.body][0] - MIN_POSTERIOR_OFFSET, f"{r.muscle}[{r.point_index}] not posterior"


def test_extension_moment_about_every_spanned_disc(muscles, paths, lm):
    """The tension pulls the upper side of every disc a muscle crosses backwards (moment about the
    lateral y axis negative = extension; the thoracolumbar tables' flexion sign is positive)."""
    disc = {}
    for k in range(len(CHAIN) - 1):
        lo, up = CHAIN[k], CHAIN[k + 1]
        low_plate = lm[("sacrum", "endplate_superior_below_L5")] if lo == "sacrum" else lm[(lo, "endplate_superior_centre")]
        disc[k] = 0.5 * (low_plate + lm[(up, "endplate_inferior_centre")])
    for name in muscles.name[muscles.included == "true"]:
        p = paths[paths.muscle == name].sort_values("point_index")
        pts, idx = p[["x_m", "y_m", "z_m"]].to_numpy(), [CHAIN.index(b) for b in p.body]
        spanned = 0
        for i in range(len(pts) - 1):
            if idx[i] == idx[i + 1]:
                continue
            (i_lo, p_lo), (i_up, p_up) = sorted([(idx[i], pts[i]), (idx[i + 1], pts[i + 1])], key=lambda x: x[0])
            e = (p_lo - p_up) / np.linalg.norm(p_lo - p_up)  # force on the upper side
            for k in range(i_lo, i_up):
                m_y = np.cross(p_up - disc[k], e)[1]
                assert m_y < 0, f"{name}: segment {i} gives a flexion moment about the {CHAIN[k]}-{CHAIN[k + 1]} disc"
                spanned += 1
        assert spanned >= 1, name


def test_included_muscles_have_positive_parameters_and_span_two_bodies(muscles, paths):
    assert set(muscles.included) <= {"true", "false"}
    inc = muscles[muscles.included == "true"]
    assert (inc.max_isometric_force_N > 0).all()
    assert (inc.optimal_fibre_length_m > 0).all()
    assert (inc.tendon_slack_length_m >= 0).all()
    assert (inc.pennation_at_optimal_rad == 0).all()
    assert (inc.mtu_length_rest_m > inc.tendon_slack_length_m).all()
    for row in muscles.itertuples():
        p = paths[paths.muscle == row.name]
        if row.included == "true":
            assert row.n_points >= 2 and p.body.nunique() >= 2, row.name
        else:
            assert row.note.startswith("EXCLUDED"), f"{row.name}: excluded without a reason"


def test_rest_state_consistent_with_paths_and_parameters(muscles, paths):
    for row in muscles.itertuples():
        L = path_length(muscle_path_points(paths, row.name))
        assert row.mtu_length_rest_m == pytest.approx(L, abs=LENGTH_TOL), row.name
        fibre = row.mtu_length_rest_m - row.tendon_slack_length_m  # pennation 0
        assert row.fibre_length_rest_m == pytest.approx(fibre, abs=3 * LENGTH_TOL), row.name
        assert row.normalised_fibre_length_rest == pytest.approx(row.fibre_length_rest_m / row.optimal_fibre_length_m,
                                                                 abs=2e-6), row.name
        assert 0.4 < row.normalised_fibre_length_rest < 1.6, row.name
        assert row.passive_force_rest_N == pytest.approx(float(muscle_force(L, 0.0, 0.0, muscle_parameters(row))),
                                                         abs=1e-4), row.name


def test_parameters_follow_the_stated_rule(muscles, provenance):
    """class source: pair means of the MuJoCo normalisation x s; class fallback: tendon 0 and the source's
    resting normalised fibre length (values quoted in the provenance)."""
    s = provenance["frame"]["scale"]
    by_name = muscles.set_index("name")
    for base, rec in provenance["parameters"]["per_pair"].items():
        for tag in ("r", "l"):
            d = rec[tag]
            (r0, r1), (lr0, lr1) = d["range"], d["lengthrange_m"]
            L0 = (lr1 - lr0) / (r1 - r0)
            assert d["L0_formula_m"] == pytest.approx(L0, abs=1e-6)
            assert d["LT_formula_m"] == pytest.approx(lr0 - r0 * L0, abs=1e-6)
            assert d["rest_lnorm_source"] == pytest.approx(r0 + (d["rest_length_source_m"] - lr0) / L0, abs=2e-4)
        row = by_name.loc[f"{base}_r"]
        assert row.max_isometric_force_N == pytest.approx(0.5 * (rec["r"]["force_N"] + rec["l"]["force_N"]), abs=1e-6)
        if rec["class"] == "source":
            assert "MuJoCo normalisation" in row.note
            assert all(rec[t]["LT_formula_m"] >= 0 and rec[t]["rest_inside_lengthrange"] for t in "rl")
            assert row.optimal_fibre_length_m == pytest.approx(
                s * 0.5 * (rec["r"]["L0_formula_m"] + rec["l"]["L0_formula_m"]), abs=1e-6)
            assert row.tendon_slack_length_m == pytest.approx(
                s * 0.5 * (rec["r"]["LT_formula_m"] + rec["l"]["LT_formula_m"]), abs=1e-6)
        else:
            assert rec["class"] == "fallback" and "ASSUMPTION fallback" in row.note
            assert row.tendon_slack_length_m == 0.0
            inside = [rec[t]["rest_lnorm_source"] for t in "rl" if rec[t]["rest_inside_lengthrange"]]
            expected = np.mean(inside) if inside else 1.0
            assert row.normalised_fibre_length_rest == pytest.approx(expected, abs=2e-4), base


def test_total_force_per_group_equals_source_sum(muscles, provenance):
    for group, d in provenance["summary"]["groups"].items():
        inc = muscles[(muscles.group == group) & (muscles.included == "true")]
        assert inc.max_isometric_force_N.sum() == pytest.approx(d["F_max_total_included_N"], abs=1e-4), group
        src = sum(rec[t]["force_N"] for base, rec in provenance["parameters"]["per_pair"].items()
                  if GROUP_OF_PREFIX[base.split("_")[0]] == group for t in "rl")
        assert d["F_max_total_source_N"] == pytest.approx(src, abs=1e-6), group
        if d["n_excluded"] == 0:  # pair means conserve the source sum
            assert d["F_max_total_included_N"] == pytest.approx(src, abs=1e-4), group
    assert provenance["summary"]["groups"]["iliocostalis"]["F_max_total_source_N"] == pytest.approx(1176.3046, abs=1e-3)
    assert provenance["summary"]["groups"]["longissimus"]["F_max_total_source_N"] == pytest.approx(1557.36761, abs=1e-3)
    assert provenance["summary"]["groups"]["multifidus"]["F_max_total_source_N"] == pytest.approx(1045.2565, abs=1e-3)
