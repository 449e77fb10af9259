"""Tests of the curated reference datasets in reference_data/ (fast, < 10 s).

* the derivation script reproduces the committed files byte for byte (needs ../shared);
* every dataset folder carries a provenance.yaml with the required keys, whose source SHA-1s match
  ../shared, and no committed file is a verbatim copy of a source file;
* physics / consistency checks on the data themselves (these can fail if a derivation goes wrong).
"""
from __future__ import annotations

import hashlib
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spine_model import REPO
from derivation import reference_data
import yaml


from spine_model.laws.tissue import ligament_elastic_force  # noqa: E402
from numeric_compare import DERIVED_TABLES, assert_files_match  # noqa: E402
SHARED = REPO.parent / "shared"
RD = REPO / "reference_data"
DERIVATION = "derivation.reference_data"

#: folders written by derivation/reference_data.py
DERIVED_DATASETS = [
    "panjabi2001_cervical_flexibility",
    "panjabi2001_abstract",
    "moroney1988_segment_loads",
    "mattucci2015_ligaments",
    "paper_table1",
    "paper_findings",
    "panjabi1976_thoracic_axial",
    "wilke2017_thoracic_axial_rotation",
    "wilke2017_thoracic_rom_abstract",
    "yamamoto1989_lumbar_flexibility",
    "demetropoulos1998_lumbar",
]
REQUIRED_KEYS = ["citation", "figure_table", "obtained", "units", "sign_convention", "licence",
                 "source_files", "derivation_script", "derivation_function"]
LEVELS = ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7"]
DIRECTIONS = ["flexion_extension", "lateral_bending", "axial_rotation"]
LIGAMENTS = ["ALL", "PLL", "LF", "ISL", "CL"]

needs_shared = pytest.mark.skipif(
    not (SHARED / "reference_sources").is_dir(),
    reason=f"{SHARED}/reference_sources not found (the derivation needs ../shared beside the repo)")


def _sha1(path: Path) -> str:
    return hashlib.sha1(path.read_bytes()).hexdigest()


def _provenance(folder: Path) -> dict:
    return yaml.safe_load((folder / "provenance.yaml").read_text(encoding="utf-8"))


def _law_N(d_mm, k_N_per_mm, toe_mm):
    """The project's law in mm / N units."""
    return np.array([ligament_elastic_force(float(d) * 1e-3, k_N_per_mm * 1e3, toe_mm * 1e-3)
                     for d in np.atleast_1d(d_mm)])


# =============================================================================================
# reproducibility and provenance
# =============================================================================================
@pytest.fixture(scope="module")
def derived(tmp_path_factory) -> Path:
    if not (SHARED / "reference_sources").is_dir():
        pytest.skip(f"{SHARED}/reference_sources not found")
    out = tmp_path_factory.mktemp("reference_data")
    res = subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(SHARED), "--out", str(out)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    return out


@needs_shared
def test_derivation_reproduces_committed_files(derived):
    for name in DERIVED_DATASETS:
        new = sorted(p.name for p in (derived / name).iterdir())
        committed = sorted(p.name for p in (RD / name).iterdir())
        assert new == committed, f"{name}: derived files {new} != committed {committed}"
        for fname in new:
            assert_files_match(derived / name / fname, RD / name / fname, DERIVED_TABLES)


@needs_shared
def test_rerun_is_deterministic(derived, tmp_path):
    # byte for byte on purpose: two runs on the same machine use the same kernels, so any
    # difference is nondeterminism in the script (set order, unseeded randomness), not round-off
    subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(SHARED), "--out", str(tmp_path)],
                   check=True, capture_output=True, timeout=120)
    for name in DERIVED_DATASETS:
        for p in (derived / name).iterdir():
            assert p.read_bytes() == (tmp_path / name / p.name).read_bytes(), f"{name}/{p.name}"


def test_script_refuses_missing_shared(tmp_path):
    res = subprocess.run([sys.executable, "-m", DERIVATION, "--shared", str(tmp_path / "nope"),
                          "--out", str(tmp_path / "out")], capture_output=True, text=True, timeout=60)
    assert res.returncode != 0 and "reference_sources" in res.stderr
    assert not (tmp_path / "out").exists()


def test_every_dataset_folder_has_provenance_with_required_keys():
    folders = [p for p in sorted(RD.iterdir()) if p.is_dir()]
    assert {f.name for f in folders} >= set(DERIVED_DATASETS)
    for folder in folders:
        assert (folder / "provenance.yaml").is_file(), f"{folder.name}: no provenance.yaml"
        prov = _provenance(folder)
        missing = [k for k in REQUIRED_KEYS if not prov.get(k)]
        assert not missing, f"{folder.name}/provenance.yaml lacks {missing}"
        for entry in prov["source_files"]:
            assert set(entry) >= {"path", "sha1"} and re.fullmatch(r"[0-9a-f]{40}", entry["sha1"])


def test_derivation_function_named_in_provenance_exists():
    text = Path(reference_data.__file__).read_text(encoding="utf-8")
    for name in DERIVED_DATASETS:
        fn = _provenance(RD / name)["derivation_function"]
        assert re.search(rf"^def {fn}\(", text, re.M), f"{name}: {fn} not in derivation/reference_data.py"


@needs_shared
def test_source_sha1_match_shared_and_no_verbatim_copies():
    for name in DERIVED_DATASETS:
        prov = _provenance(RD / name)
        src = {}
        for entry in prov["source_files"]:
            path = SHARED / entry["path"]
            assert path.is_file(), f"{name}: source {entry['path']} missing"
            assert _sha1(path) == entry["sha1"], f"{name}: {entry['path']} changed since derivation"
            src[entry["sha1"]] = entry["path"]
        for p in (RD / name).iterdir():
            assert _sha1(p) not in src, f"{name}/{p.name} is a verbatim copy of {src[_sha1(p)]}"


# =============================================================================================
# Panjabi 2001 flexibility
# =============================================================================================
@pytest.fixture(scope="module")
def flex() -> pd.DataFrame:
    return pd.read_csv(RD / "panjabi2001_cervical_flexibility" / "flexibility.csv")


def _rot_at(branch: pd.DataFrame, target: float) -> float:
    """Rotation at ``target`` Nm: interpolation, or extrapolation from the two outermost points."""
    b = branch.sort_values("moment_Nm")
    m, r = b.moment_Nm.to_numpy(), b.rotation_deg.to_numpy()
    if target > m[-1]:
        return r[-1] + (r[-1] - r[-2]) / (m[-1] - m[-2]) * (target - m[-1])
    if target < m[0]:
        return r[0] + (r[1] - r[0]) / (m[1] - m[0]) * (target - m[0])
    return float(np.interp(target, m, r))


@pytest.fixture(scope="module")
def rom(flex) -> dict:
    out = {}
    for (lv, dr), g in flex.groupby(["level", "direction"]):
        br = g[~g.neutral_zone]
        plus = _rot_at(br[br.moment_Nm > 0], 1.0)
        minus = _rot_at(br[br.moment_Nm < 0], -1.0)
        out[(lv, dr)] = (plus, minus, plus - minus)
    return out


def test_panjabi_layout(flex):
    assert list(flex.columns) == ["level", "direction", "point", "moment_Nm", "rotation_deg",
                                  "neutral_zone"]
    assert set(flex.level) == set(LEVELS) and set(flex.direction) == set(DIRECTIONS)
    assert flex.neutral_zone.dtype == bool
    assert (flex.neutral_zone == (flex.moment_Nm.abs() < 0.05)).all()
    for (lv, dr), g in flex.groupby(["level", "direction"]):
        assert list(g.point) == list(range(1, len(g) + 1)), (lv, dr)
        assert g.moment_Nm.iloc[0] > 0.95 and g.moment_Nm.iloc[-1] < -0.95, (lv, dr)  # +1 -> -1 Nm
        assert 2 <= g.neutral_zone.sum() <= 3, (lv, dr)
    assert flex.moment_Nm.abs().max() < 1.05


def test_panjabi_rotation_increases_with_moment_on_each_branch(flex):
    """Each loading branch (one moment sign, neutral-zone points excluded) is strictly monotone,
    has the sign of its moment, and lies outside the neutral zone."""
    for (lv, dr), g in flex.groupby(["level", "direction"]):
        nz = g[g.neutral_zone].rotation_deg
        for sign in (1, -1):
            br = g[(~g.neutral_zone) & (np.sign(g.moment_Nm) == sign)].sort_values("moment_Nm")
            assert len(br) >= 3, (lv, dr, sign)
            assert (np.diff(br.rotation_deg) > 0).all(), f"{lv} {dr}: not monotone ({sign:+d} branch)"
            assert (np.sign(br.rotation_deg) == sign).all(), (lv, dr, sign)
            if sign > 0:
                assert br.rotation_deg.min() > nz.max(), (lv, dr)
            else:
                assert br.rotation_deg.max() < nz.min(), (lv, dr)


def test_panjabi_rom_file_matches_curves(rom):
    tab = pd.read_csv(RD / "panjabi2001_cervical_flexibility" / "rom_1Nm.csv")
    assert len(tab) == len(LEVELS) * len(DIRECTIONS)
    for r in tab.itertuples():
        plus, minus, total = rom[(r.level, r.direction)]
        assert r.rotation_at_plus_1Nm_deg == pytest.approx(plus, abs=1.5e-3)
        assert r.rotation_at_minus_1Nm_deg == pytest.approx(minus, abs=1.5e-3)
        assert r.rom_deg == pytest.approx(total, abs=2e-3)
        assert r.rom_deg > 0


@pytest.fixture(scope="module")
def abstract() -> dict:
    v = pd.read_csv(RD / "panjabi2001_abstract" / "values.csv")
    return dict(zip(v.finding, v.value))


def test_panjabi_abstract_values(abstract):
    assert abstract == {"largest_flexion": 12.3, "largest_extension": 20.2, "axial_rotation": 56.7,
                        "mean_lateral_bending_rom": 7.9}


def test_panjabi_rom_agrees_with_abstract_where_comparable(rom, abstract):
    """C1-C2 flexion and C0-C1 extension (one side, at +-1 Nm) and the mean over C0-C1..C6-C7 of
    the both-sides lateral bending ROM agree with the abstract within 0.5 deg; the largest flexion
    and extension are at the levels the abstract names."""
    fe = {lv: rom[(lv, "flexion_extension")] for lv in LEVELS}
    assert max(LEVELS, key=lambda lv: fe[lv][0]) == "C1-C2"
    assert min(LEVELS, key=lambda lv: fe[lv][1]) == "C0-C1"
    assert abs(fe["C1-C2"][0] - abstract["largest_flexion"]) <= 0.5
    assert abs(-fe["C0-C1"][1] - abstract["largest_extension"]) <= 0.5
    lb_mean = np.mean([rom[(lv, "lateral_bending")][2] for lv in LEVELS])
    assert abs(lb_mean - abstract["mean_lateral_bending_rom"]) <= 0.5


def test_panjabi_c1c2_axial_rotation_is_the_both_sides_rom_but_off_by_about_2_deg(rom, abstract):
    """Known discrepancy, recorded in the provenance: the abstract's 56.7 deg C1-C2 axial rotation
    can only be the both-sides ROM (one side is 22 deg left, 33 deg right), but the digitised
    average curves give about 54.8 deg, 1.9 deg less: NOT within 0.5 deg. Guard the size of the
    gap (< 5 %) so a broken derivation still fails."""
    plus, minus, total = rom[("C1-C2", "axial_rotation")]
    stated = abstract["axial_rotation"]
    assert abs(plus - stated) > 10 and abs(-minus - stated) > 10
    assert 0.5 < abs(total - stated) < 0.05 * stated
    # and it is still the largest axial rotation of all levels
    assert max(LEVELS, key=lambda lv: rom[(lv, "axial_rotation")][2]) == "C1-C2"


# =============================================================================================
# Mattucci 2015 ligaments
# =============================================================================================
@pytest.fixture(scope="module")
def corridors() -> pd.DataFrame:
    return pd.read_csv(RD / "mattucci2015_ligaments" / "corridors.csv")


@pytest.fixture(scope="module")
def laws() -> pd.DataFrame:
    return pd.read_csv(RD / "mattucci2015_ligaments" / "ligament_laws.csv").set_index("ligament")


@pytest.fixture(scope="module")
def failures() -> pd.DataFrame:
    return pd.read_csv(RD / "mattucci2015_ligaments" / "failure_points.csv")


def test_corridor_layout(corridors, laws):
    assert list(corridors.columns) == ["ligament", "displacement_mm", "force_mean_N", "force_sd_N",
                                       "n_specimens"]
    assert list(dict.fromkeys(corridors.ligament)) == LIGAMENTS
    for lig, g in corridors.groupby("ligament", sort=False):
        assert len(g) == 40 and g.displacement_mm.iloc[0] == 0.0
        assert (np.diff(g.displacement_mm) > 0).all()
        n = g.n_specimens.to_numpy()
        assert n[0] == laws.loc[lig, "n_specimens"]
        assert (np.diff(n) <= 0).all() and n[-1] >= 0.8 * n[0], lig  # grid ends at the 10th pct
        assert (g.force_sd_N >= 0).all()


def test_corridor_mean_rises_with_elongation(corridors):
    """Wherever the same specimens contribute (n constant), the mean force rises strictly."""
    for lig, g in corridors.groupby("ligament", sort=False):
        m, n = g.force_mean_N.to_numpy(), g.n_specimens.to_numpy()
        same = n[1:] == n[:-1]
        assert (np.diff(m)[same] > 0).all(), lig
        assert abs(m[0]) < 1.0 and m[-1] > 20.0, lig


def test_ligament_law_parameters_positive_and_within_fit_range(laws, corridors):
    for lig in LIGAMENTS + ["SSL"]:
        assert laws.loc[lig, "stiffness_N_per_mm"] > 0 and laws.loc[lig, "toe_elongation_mm"] > 0, lig
        assert laws.loc[lig, "failure_force_N"] > 0
        assert laws.loc[lig, "failure_elongation_mm"] > laws.loc[lig, "toe_elongation_mm"], lig
    for lig, g in corridors.groupby("ligament", sort=False):
        assert laws.loc[lig, "toe_elongation_mm"] < g.displacement_mm.max(), lig


def test_fitted_laws_reproduce_corridor_mean(laws, corridors):
    """The law (spine_model.laws.tissue) with the committed parameters reproduces its mean corridor.

    Bound: RMSE below 10 % of the corridor's peak mean force and below the mean between-specimen
    SD. The fit is to the mean corridor itself (two parameters for a smooth curve; its RMSE is 1-5 %
    of the peak), so 10 % is loose enough for rounding yet fails for a wrong law, wrong units or a
    wrong parameter by more than ~10 %; the SD bound says the law's error is smaller than the
    specimens' spread, i.e. the law is a representative average ligament.
    """
    for lig, g in corridors.groupby("ligament", sort=False):
        k, toe = laws.loc[lig, "stiffness_N_per_mm"], laws.loc[lig, "toe_elongation_mm"]
        res = _law_N(g.displacement_mm, k, toe) - g.force_mean_N.to_numpy()
        rmse = math.sqrt(np.mean(res ** 2))
        assert rmse == pytest.approx(laws.loc[lig, "fit_rmse_N"], abs=0.02), lig
        assert rmse < 0.10 * g.force_mean_N.max(), lig
        assert rmse < g.force_sd_N.mean(), lig


def test_fitted_laws_are_least_squares_optima(laws, corridors):
    """A 2 % change of either parameter makes the fit worse (the committed values are a minimum)."""
    for lig, g in corridors.groupby("ligament", sort=False):
        k, toe = laws.loc[lig, "stiffness_N_per_mm"], laws.loc[lig, "toe_elongation_mm"]
        d, f = g.displacement_mm.to_numpy(), g.force_mean_N.to_numpy()

        def sse(kk, tt):
            return float(np.sum((_law_N(d, kk, tt) - f) ** 2))

        best = sse(k, toe)
        for kk, tt in [(1.02 * k, toe), (0.98 * k, toe), (k, 1.02 * toe), (k, 0.98 * toe)]:
            assert sse(kk, tt) > best, (lig, kk, tt)


def test_failure_points(laws, failures, corridors):
    assert not failures.source_file.str.contains(r"\(x\)", regex=True).any(), "(x) files must be excluded"
    for lig in LIGAMENTS:
        g = failures[failures.ligament == lig]
        assert len(g) == laws.loc[lig, "n_specimens"]
        assert laws.loc[lig, "failure_elongation_mm"] == pytest.approx(g.failure_elongation_mm.median(),
                                                                        abs=1e-3)
        assert laws.loc[lig, "failure_force_N"] == pytest.approx(g.failure_force_N.median(), abs=0.01)
        # the maximum force of the full curve is at least the force where the no-failure curve stops
        assert (g.failure_force_N >= g.nofailure_end_force_N - 0.01).all(), lig
        # failure lies at or beyond damage onset (the end of the No_Failure curve). Not strictly:
        # for most specimens the No_Failure curve ends exactly at the peak-force point (see the
        # provenance notes), so the medians tie (they do for all five types).
        assert laws.loc[lig, "failure_elongation_mm"] >= g.nofailure_end_displacement_mm.median() - 1e-6, lig
        # per specimen, the peak force is at most a few data points before damage onset
        assert (g.failure_elongation_mm >= g.nofailure_end_displacement_mm - 0.1).all(), lig
        # and well beyond the corridor (which ends at the 10th percentile of damage onset)
        assert laws.loc[lig, "failure_elongation_mm"] > corridors[corridors.ligament == lig].displacement_mm.max()


@pytest.fixture(scope="module")
def specimens() -> pd.DataFrame:
    return pd.read_csv(RD / "mattucci2015_ligaments" / "specimens.csv",
                       dtype={"specimen": str, "side": str, "level": str}, keep_default_na=False)


SPECIMEN_KEY = ["ligament", "specimen", "side", "level"]
ROUND_MM, ROUND_N = 0.5e-4, 0.5e-3  # half a unit of the last decimal of specimens.csv


def _curves(specimens: pd.DataFrame):
    return specimens.groupby(SPECIMEN_KEY, sort=False)


def test_mattucci_files_are_documented_in_provenance():
    folder = RD / "mattucci2015_ligaments"
    documented = set(_provenance(folder)["files"])
    assert {p.name for p in folder.glob("*.csv")} == documented
    assert "specimens.csv" in documented


def test_specimens_layout_matches_failure_points(specimens, failures, laws):
    assert list(specimens.columns) == SPECIMEN_KEY + ["point", "elongation_mm", "force_N"]
    assert list(dict.fromkeys(specimens.ligament)) == LIGAMENTS
    keys = [key for key, _ in _curves(specimens)]  # order of first appearance
    fp = failures.fillna({"side": ""})
    assert keys == [tuple(r) for r in fp[SPECIMEN_KEY].astype(str).itertuples(index=False)]
    for lig in LIGAMENTS:
        assert specimens[specimens.ligament == lig].groupby(SPECIMEN_KEY).ngroups == laws.loc[lig, "n_specimens"]
    prov = _provenance(RD / "mattucci2015_ligaments")
    for _, g in _curves(specimens):
        assert list(g.point) == list(range(1, len(g) + 1))
    for row, (_, g) in zip(fp.itertuples(index=False), _curves(specimens)):
        # the curve is the No_Failure curve behind failure_points.csv (its last and largest elongation)
        assert g.elongation_mm.iloc[-1] == pytest.approx(row.nofailure_end_displacement_mm, abs=6e-4)
        assert g.elongation_mm.max() == pytest.approx(row.nofailure_max_displacement_mm, abs=6e-4)
        assert g.force_N.iloc[-1] == pytest.approx(row.nofailure_end_force_N, abs=6e-3)
    for lig in LIGAMENTS:
        n = specimens[specimens.ligament == lig].groupby(SPECIMEN_KEY).size()
        assert [n.min(), n.max()] == prov["fit_diagnostics"][lig]["points_per_specimen_min_max"]


def test_specimen_curves_physics(specimens):
    """Every curve starts at (0, 0) and ends in tension; elongation and force as recorded.

    Strict monotonicity of elongation and non-negative force do NOT hold in the source data (they
    are kept as measured, see provenance): 76 steps back (up to 0.078 mm, in the later part of the
    curves) and 22 repeated elongations over 72 curves; negative forces (down to -1.65 N) at the
    start of 15 curves. So this checks the documented bounds instead: no step back larger than
    fit_diagnostics.largest_backward_displacement_step_mm, no elongation below the start, negative
    forces only in the initial run before the force first becomes positive (a zero offset, not a
    compression) and not below fit_diagnostics.lowest_force_N.
    """
    diag = _provenance(RD / "mattucci2015_ligaments")["fit_diagnostics"]
    for (lig, spec, side, level), g in _curves(specimens):
        name = f"{lig} {spec} {side} {level}"
        e, f = g.elongation_mm.to_numpy(), g.force_N.to_numpy()
        assert abs(e[0]) <= ROUND_MM and abs(f[0]) <= ROUND_N, f"{name}: starts at ({e[0]}, {f[0]})"
        assert (e >= 0.0).all(), name
        assert -np.diff(e).max() <= diag[lig]["largest_backward_displacement_step_mm"] + 2 * ROUND_MM, name
        assert e[-1] > 1.0 and f[-1] > 10.0 and f.max() > 20.0, name  # ends loaded in tension
        first_positive = int(np.argmax(f > 0.0))
        assert (f[first_positive:] >= 0.0).all(), f"{name}: negative force after loading began"
        assert f.min() >= diag[lig]["lowest_force_N"] - 0.005, name


@needs_shared
def test_specimens_are_the_source_curves_rounded(specimens, failures):
    """Independent of the script's formatting: each curve equals its source No_Failure file
    (same points, same order) to the rounding of specimens.csv."""
    mdir = SHARED / "reference_sources" / "arcgen_nbdl15g_matlab" / "Mattucci_Ligament_Data"
    for row, (_, g) in zip(failures.itertuples(index=False), _curves(specimens)):
        src = np.loadtxt(mdir / row.source_file, delimiter=",", ndmin=2)
        assert len(g) == len(src), row.source_file
        assert np.abs(g.elongation_mm.to_numpy() - src[:, 0]).max() <= ROUND_MM + 1e-9, row.source_file
        assert np.abs(g.force_N.to_numpy() - src[:, 1]).max() <= ROUND_N + 1e-9, row.source_file


def test_ssl_mapping_from_bilinear_compilation(laws):
    """SSL: linear slope = E_large A / L, law force at the transition elongation eps_t L equals the
    bilinear force E_small A eps_t, and the law reaches the stated failure load at failure_elongation."""
    comp = pd.read_csv(RD / "mattucci2015_ligaments" / "literature_compilation.csv").set_index("ligament")
    assert list(comp.index) == ["ALL", "PLL", "LF", "ISL", "SSL"]
    s = comp.loc["SSL"]
    assert (s.e_small_MPa, s.transition_strain_pct, s.e_large_MPa, s.area_mm2, s.length_mm,
            s.failure_load_N) == (8, 20, 15, 23, 11, 200)
    k, toe = laws.loc["SSL", "stiffness_N_per_mm"], laws.loc["SSL", "toe_elongation_mm"]
    assert k == pytest.approx(s.e_large_MPa * s.area_mm2 / s.length_mm, rel=1e-4)
    eps_t = s.transition_strain_pct / 100.0
    d_t = eps_t * s.length_mm
    assert _law_N(d_t, k, toe)[0] == pytest.approx(s.e_small_MPa * s.area_mm2 * eps_t, rel=1e-3)
    assert _law_N(laws.loc["SSL", "failure_elongation_mm"], k, toe)[0] == pytest.approx(200, rel=1e-3)
    assert laws.loc["SSL", "failure_force_N"] == s.failure_load_N
    assert "secondary" in laws.loc["SSL", "source"]
    # the derived columns of every row follow the same mapping
    for lig, r in comp.iterrows():
        assert r.derived_stiffness_N_per_mm == pytest.approx(r.e_large_MPa * r.area_mm2 / r.length_mm,
                                                              abs=1e-4)
        dt = r.transition_strain_pct / 100 * r.length_mm
        assert r.derived_toe_elongation_mm == pytest.approx(2 * dt * (1 - r.e_small_MPa / r.e_large_MPa),
                                                             abs=1e-4)
        assert r.derived_toe_within_transition == (r.derived_toe_elongation_mm <= dt)


# =============================================================================================
# seed paper: Table 1 and findings; Moroney loads
# =============================================================================================
TABLE1 = {  # the paper's Table 1, transcribed independently of the derivation script
    ("none", "max_tension"): [95, 62, 25, 2, 0],
    ("passive", "max_tension"): [223, 132, 64, 31, 0],
    ("active", "max_tension"): [103, 47, 13, 3, 0],
    ("none", "max_compression"): [224, 273, 281, 279, 265],
    ("passive", "max_compression"): [257, 303, 294, 310, 289],
    ("active", "max_compression"): [394, 417, 432, 423, 402],
}
DISC_LEVELS = ["C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7"]


@pytest.fixture(scope="module")
def table1() -> dict:
    t = pd.read_csv(RD / "paper_table1" / "table1_disc_forces.csv")
    assert list(t.columns) == ["muscles", "quantity", "level", "force_N"]
    assert len(t) == 30 and t.force_N.notna().all()
    out = {}
    for (mu, q), g in t.groupby(["muscles", "quantity"], sort=False):
        assert list(g.level) == DISC_LEVELS
        out[(mu, q)] = list(g.force_N)
    return out


def test_table1_reproduces_paper_exactly(table1):
    assert table1 == TABLE1


def test_table1_trends_stated_in_paper(table1):
    """The paper's statements on Table 1 hold in the data (non-strict where all are 0 N at C6-C7)."""
    for mu in ("none", "passive", "active"):
        t = table1[(mu, "max_tension")]
        assert all(a >= b for a, b in zip(t, t[1:])) and t[0] > t[-1]
    none, pas, act = (np.array(table1[(m, "max_tension")]) for m in ("none", "passive", "active"))
    assert (pas >= none).all() and (pas[none > 0] > none[none > 0]).all()
    assert (np.abs(act - none) <= np.abs(pas - none)).all()
    cn, cp, ca = (np.array(table1[(m, "max_compression")]) for m in ("none", "passive", "active"))
    assert (ca > cp).all() and (ca > cn).all()
    assert (np.abs(cp - cn) < np.abs(ca - cn)).all()


def test_findings():
    f = pd.read_csv(RD / "paper_findings" / "findings.csv", dtype=str, keep_default_na=False)
    assert list(f.columns) == ["finding_id", "case", "quantity", "statement", "stated_value", "unit",
                               "quote"]
    assert f.finding_id.is_unique and f.quantity.is_unique
    assert set(f.case) == {"whiplash_8.5g", "whiplash_all_g", "whiplash_8.5g_muscles"}
    for r in f.itertuples():
        assert r.statement and r.quote
        if r.stated_value:
            assert r.unit, r.finding_id
            assert all(re.fullmatch(r"\d+(\.\d+)?", p) for p in r.stated_value.split("..")), r.finding_id
        else:
            assert not r.unit, r.finding_id
    val = dict(zip(f.quantity, f.stated_value))
    assert val["head_z_displacement_min"] == "60" and val["s_shape_time"] == "60"
    assert val["time_of_max_head_neck_extension"] == "130"
    assert val["upper_levels_flexion_to_extension_window"] == "75..100"


@needs_shared
def test_finding_quotes_are_verbatim_in_seed():
    seed = re.sub(r"\s+", " ", (SHARED / "seed" / "000_4ae7fde00765549f.txt").read_text(encoding="utf-8"))
    f = pd.read_csv(RD / "paper_findings" / "findings.csv", dtype=str, keep_default_na=False)
    for r in f.itertuples():
        assert r.quote in seed, r.finding_id


def test_moroney_loads():
    t = pd.read_csv(RD / "moroney1988_segment_loads" / "loads.csv")
    assert list(t.columns) == ["load", "value", "unit", "source"]
    assert dict(zip(t.load, zip(t.value, t.unit))) == {
        "compression_force": (73.6, "N"), "shear_force": (39.0, "N"), "moment": (2.16, "Nm")}
    assert t.source.str.contains("Moroney").all()


# =============================================================================================
# NBDL 15 g frontal volunteers (Ewing & Thomas 1972), head and T1
# =============================================================================================
NBDL = RD / "nbdl15g_frontal"
NBDL_SUBJECTS = ["PID1635", "PID1636", "PID1637", "PID1638", "PID1639", "PID1641", "PID1644"]
NBDL_STATS = ["mean", "mean_minus_1SD", "mean_plus_1SD"]
NBDL_COLUMNS = {
    "head": ["x_accel_g", "z_accel_g", "y_rot_accel_rad_per_s2", "x_disp_mm", "z_disp_mm", "y_rot_deg"],
    "t1": ["x_accel_g", "z_accel_g", "x_disp_mm", "z_disp_mm", "y_rot_deg"],
}
NBDL_T = np.arange(599) * 0.5


@pytest.fixture(scope="module")
def nbdl() -> dict:
    """{body: {subject: DataFrame indexed by sample}} from the committed tables."""
    out = {}
    for body in NBDL_COLUMNS:
        df = pd.read_csv(NBDL / f"{body}.csv")
        out[body] = {s: g.reset_index(drop=True) for s, g in df.groupby("subject", sort=False)}
    return out


def _nbdl_matrix(nbdl, body, col, subjects=NBDL_SUBJECTS) -> np.ndarray:
    return np.column_stack([nbdl[body][s][col].to_numpy() for s in subjects])


def _dd_g(x_mm):
    """Second time derivative in g of displacements in mm: Savitzky-Golay, 41 samples (20 ms), cubic."""
    from scipy.signal import savgol_filter
    return savgol_filter(x_mm, 41, 3, deriv=2, delta=0.5e-3, axis=0) * 1e-3 / 9.80665


def _smooth(a):
    from scipy.signal import savgol_filter
    return savgol_filter(a, 41, 3, axis=0)


@needs_shared
def test_nbdl_derivation_reproduces_committed_files_and_no_verbatim_copies(derived):
    new = sorted(p.name for p in (derived / NBDL.name).iterdir())
    assert new == sorted(p.name for p in NBDL.iterdir())
    assert new == ["head.csv", "peaks.csv", "provenance.yaml", "t1.csv", "zero_flags.csv"]
    for fname in new:
        assert_files_match(derived / NBDL.name / fname, NBDL / fname, DERIVED_TABLES)
    prov = _provenance(NBDL)
    assert prov["derivation_function"] == "derive_nbdl15g_frontal"
    assert not [k for k in REQUIRED_KEYS if not prov.get(k)]
    src = {}
    for entry in prov["source_files"]:
        assert _sha1(SHARED / entry["path"]) == entry["sha1"], entry["path"]
        src[entry["sha1"]] = entry["path"]
    assert len(src) == 23  # 11 channels x (subjects, point-wise average) + README
    for p in NBDL.iterdir():
        assert _sha1(p) not in src, f"{p.name} is a verbatim copy of {src[_sha1(p)]}"


def test_nbdl_layout(nbdl):
    for body, cols in NBDL_COLUMNS.items():
        df = pd.read_csv(NBDL / f"{body}.csv")
        assert list(df.columns) == ["subject", "time_ms"] + cols
        assert list(nbdl[body]) == NBDL_SUBJECTS + NBDL_STATS
        for s, g in nbdl[body].items():
            assert len(g) == 599, (body, s)
            np.testing.assert_allclose(g.time_ms.to_numpy(), NBDL_T, atol=0, rtol=0)
            assert np.isfinite(g[cols].to_numpy()).all(), (body, s)
            assert (g[cols].iloc[0] == 0).all(), (body, s)  # the t = 0 reference


def test_nbdl_signs_and_units(nbdl):
    """Frontal deceleration: head forward (+x) and down (-z), flexion (+y rot); T1 decelerates."""
    hx, hz, hr = (_nbdl_matrix(nbdl, "head", c) for c in ["x_disp_mm", "z_disp_mm", "y_rot_deg"])
    assert (hx.max(axis=0) > 140).all() and (hx.max(axis=0) < 350).all() and (hx.min(axis=0) > -1).all()
    assert (hz.min(axis=0) < -150).all() and (hz.min(axis=0) > -250).all()
    assert (hr.max(axis=0) > 77).all() and (hr.max(axis=0) < 95).all()
    t_peak = NBDL_T[hr.argmax(axis=0)]
    assert ((t_peak > 150) & (t_peak < 175)).all()
    t1a = _nbdl_matrix(nbdl, "t1", "x_accel_g")
    assert (t1a.min(axis=0) < -20).all() and (t1a.min(axis=0) > -45).all()  # g, not m/s^2
    assert ((NBDL_T[t1a.argmin(axis=0)] > 75) & (NBDL_T[t1a.argmin(axis=0)] < 160)).all()
    ha = _nbdl_matrix(nbdl, "head", "x_accel_g")
    assert (ha.min(axis=0) < -20).all() and (ha.max(axis=0) < 5).all()
    t1x, t1r = _nbdl_matrix(nbdl, "t1", "x_disp_mm"), _nbdl_matrix(nbdl, "t1", "y_rot_deg")
    assert (t1x.max(axis=0) > 80).all() and (t1r.max(axis=0) > 15).all() and (t1r.max(axis=0) < 30).all()


def test_nbdl_head_angular_acceleration_is_rad_per_s2(nbdl):
    """Integrated twice as rad/s^2 it reproduces the head rotation (deg) to 1.5 deg up to 150 ms
    (the trapezoid integration of a 0.5 ms signal, and the film-rotation noise, stay well below
    that); in deg/s^2 it would give about 1.5 deg."""
    from scipy.integrate import cumulative_trapezoid
    alpha = _nbdl_matrix(nbdl, "head", "y_rot_accel_rad_per_s2")
    omega = cumulative_trapezoid(alpha, dx=0.5e-3, axis=0, initial=0.0)
    angle = np.degrees(cumulative_trapezoid(omega, dx=0.5e-3, axis=0, initial=0.0))
    early = NBDL_T <= 150
    err = np.abs(angle - _nbdl_matrix(nbdl, "head", "y_rot_deg"))[early]
    assert err.max() < 1.5, err.max(axis=0)


def test_nbdl_t1_x_acceleration_vs_second_derivative_of_displacement(nbdl):
    """The displacements are relative to the sled, the accelerations absolute, so
    T1 x_accel = (T1 x_disp)'' + sled acceleration. Checked: (a) sign - at each subject's T1 x_accel
    minimum, (x_disp)'' is negative too; (b) magnitude - the difference a - x'' is the same sled
    pulse in every subject: rms distance from the subjects' median below 2 g over 30-200 ms
    (the 20 ms smoothing of a 0.0155 mm-quantised displacement and the sharp 80-100 ms peaks give
    about 0.7 g; a subject with a unit or sign error would be off by 10 g or more), and that pulse
    is a deceleration of 10-17 g (the nominal 15 g test) over 115-155 ms and below 1.5 g before
    30 ms and after 215 ms, when the sled is not braking."""
    a = _nbdl_matrix(nbdl, "t1", "x_accel_g")
    dd = _dd_g(_nbdl_matrix(nbdl, "t1", "x_disp_mm"))
    diff = _smooth(a) - dd
    sled = np.median(diff, axis=1)
    win = (NBDL_T >= 30) & (NBDL_T <= 200)
    assert np.all(np.sqrt(np.mean((diff - sled[:, None])[win] ** 2, axis=0)) < 2.0)
    i = np.argmin(_smooth(a)[(NBDL_T >= 50)], axis=0) + np.flatnonzero(NBDL_T >= 50)[0]
    assert np.all(dd[i, range(7)] < -3.0)
    plateau = (NBDL_T >= 115) & (NBDL_T <= 155)
    assert -17 < np.median(sled[plateau]) < -10 and np.all(sled[plateau] < -8)
    assert np.abs(sled[(NBDL_T < 30) | (NBDL_T > 215)]).max() < 1.5


def test_nbdl_accelerations_are_in_sled_axes_not_anatomical(nbdl):
    """Rotating the head accelerations by the head angle (up to 94 deg) into the sled frame makes
    the residual against x'' + sled and z'' at least 1.5 times worse: the given components are
    along the sled axes."""
    sled = np.median(_smooth(_nbdl_matrix(nbdl, "t1", "x_accel_g"))
                     - _dd_g(_nbdl_matrix(nbdl, "t1", "x_disp_mm")), axis=1)
    r = np.radians(_nbdl_matrix(nbdl, "head", "y_rot_deg"))
    ax, az = (_smooth(_nbdl_matrix(nbdl, "head", c)) for c in ["x_accel_g", "z_accel_g"])
    ddx, ddz = (_dd_g(_nbdl_matrix(nbdl, "head", c)) for c in ["x_disp_mm", "z_disp_mm"])
    win = (NBDL_T >= 30) & (NBDL_T <= 200)

    def rms(gx, gz):
        return float(np.sqrt(np.mean((gx - ddx - sled[:, None])[win] ** 2)
                             + np.mean((gz - ddz)[win] ** 2)))
    as_given = rms(ax, az)
    for s in (+1, -1):
        rotated = rms(ax * np.cos(r) + s * az * np.sin(r), -s * ax * np.sin(r) + az * np.cos(r))
        assert rotated > 1.5 * as_given, (as_given, rotated)


def test_nbdl_mean_and_sd_are_pointwise_statistics_of_the_subjects(nbdl):
    """Recomputed from the committed (6-significant-digit) subject values: the mean and the sample
    SD (ddof 1) agree with the committed statistics within 2e-5 x the channel's peak |value|
    (each committed value carries a rounding error <= 5e-6 relative; the source files agree to
    1e-7)."""
    for body, cols in NBDL_COLUMNS.items():
        for col in cols:
            v = _nbdl_matrix(nbdl, body, col)
            mean, lo, hi = (nbdl[body][s][col].to_numpy() for s in NBDL_STATS)
            tol = 2e-5 * np.abs(v).max() + 1e-9
            assert np.abs(v.mean(axis=1) - mean).max() < tol, (body, col)
            sd = v.std(axis=1, ddof=1)
            assert np.abs(mean - sd - lo).max() < 2 * tol, (body, col)
            assert np.abs(mean + sd - hi).max() < 2 * tol, (body, col)


@needs_shared
def test_nbdl_committed_values_match_source_to_6_significant_digits(nbdl):
    src = SHARED / "reference_sources/arcgen_nbdl15g_matlab/csv"
    for body, name in [("head", "Head"), ("t1", "T1")]:
        for col, chan in zip(NBDL_COLUMNS[body], (["XAccel", "ZAccel", "YrotAccel", "XDisp", "ZDisp",
                                                    "YrotDisp"] if body == "head" else
                                                   ["XAccel", "ZAccel", "XDisp", "ZDisp", "YrotDisp"])):
            s = pd.read_csv(src / f"NBDL15g_{name}_{chan}.csv")
            a = pd.read_csv(src / f"NBDL15g_{name}_{chan}_PointWiseAvg.csv")
            ref = np.column_stack([s[NBDL_SUBJECTS].to_numpy(), a.iloc[:, 1:].to_numpy()])
            got = _nbdl_matrix(nbdl, body, col, NBDL_SUBJECTS + NBDL_STATS)
            np.testing.assert_allclose(got, ref, rtol=5.01e-6, atol=1e-12, err_msg=f"{body} {col}")


def test_nbdl_zero_flags_list_every_exact_zero_run(nbdl):
    flags = pd.read_csv(NBDL / "zero_flags.csv")
    assert set(flags.assessment) <= {"consistent", "harmless", "suspect"}
    assert not (flags.kind == "trailing").any()
    assert not (flags.assessment == "suspect").any(), flags[flags.assessment == "suspect"]
    n = 0
    for body, cols in NBDL_COLUMNS.items():
        for col in cols:
            for s in NBDL_SUBJECTS:
                x = nbdl[body][s][col].to_numpy()
                z = np.concatenate([[False], x == 0, [False]])
                starts = NBDL_T[np.flatnonzero(~z[:-1] & z[1:])]
                f = flags[(flags.body == body) & (flags.channel == col) & (flags.subject == s)]
                np.testing.assert_array_equal(np.sort(f.t_start_ms.to_numpy()), starts)
                n += len(starts)
                assert x[-1] != 0
    assert n == len(flags) == _provenance(NBDL)["zero_check"]["rows_in_zero_flags_csv"]



# =============================================================================================
# NBDL 8 g frontal runs: curated like 15 g (same layout, same physics checks, 8 g bands)
# =============================================================================================
NBDL8 = RD / "nbdl8g_frontal"
NBDL8_RUNS = ["test_1587", "test_1588", "test_1590", "test_1592", "test_1593", "test_1594", "test_1595",
              "test_1596", "test_1597", "test_1649"]


@pytest.fixture(scope="module")
def nbdl8() -> dict:
    out = {}
    for body in NBDL_COLUMNS:
        df = pd.read_csv(NBDL8 / f"{body}.csv")
        out[body] = {s: g.reset_index(drop=True) for s, g in df.groupby("subject", sort=False)}
    return out


@needs_shared
def test_nbdl8g_derivation_reproduces_committed_files_within_rounding(derived):
    """A fresh derivation gives the same tables (numbers within 1e-9 relative: the committed values
    are the derivation's 6-significant-digit text) and the same provenance record."""
    new = sorted(p.name for p in (derived / NBDL8.name).iterdir())
    assert new == sorted(p.name for p in NBDL8.iterdir())
    assert new == ["head.csv", "peaks.csv", "provenance.yaml", "t1.csv", "zero_flags.csv"]
    for fname in ("head.csv", "t1.csv", "peaks.csv", "zero_flags.csv"):
        a, b = pd.read_csv(derived / NBDL8.name / fname), pd.read_csv(NBDL8 / fname)
        assert list(a.columns) == list(b.columns) and a.shape == b.shape, fname
        numeric = a.select_dtypes("number").columns
        np.testing.assert_allclose(a[numeric].to_numpy(float), b[numeric].to_numpy(float), rtol=1e-9, atol=1e-12,
                                   err_msg=fname)
        text = [c for c in a.columns if c not in numeric]
        assert a[text].fillna("").equals(b[text].fillna("")), fname
    assert _provenance(derived / NBDL8.name) == _provenance(NBDL8)
    prov = _provenance(NBDL8)
    assert prov["derivation_function"] == "derive_nbdl8g_frontal"
    assert not [k for k in REQUIRED_KEYS if not prov.get(k)]
    src = {}
    for entry in prov["source_files"]:
        assert _sha1(SHARED / entry["path"]) == entry["sha1"], entry["path"]
        src[entry["sha1"]] = entry["path"]
    assert len(src) == 23  # 11 channels x (runs, point-wise average) + README
    for p in NBDL8.iterdir():
        assert _sha1(p) not in src, f"{p.name} is a verbatim copy of {src[_sha1(p)]}"


def test_nbdl8g_layout(nbdl8):
    for body, cols in NBDL_COLUMNS.items():
        assert list(pd.read_csv(NBDL8 / f"{body}.csv").columns) == ["subject", "time_ms"] + cols
        assert list(nbdl8[body]) == NBDL8_RUNS + NBDL_STATS
        for s, g in nbdl8[body].items():
            assert len(g) == 599, (body, s)
            np.testing.assert_allclose(g.time_ms.to_numpy(), NBDL_T, atol=0, rtol=0)
            assert np.isfinite(g[cols].to_numpy()).all() and (g[cols].iloc[0] == 0).all(), (body, s)


def test_nbdl8g_signs_and_magnitudes_below_15g(nbdl8, nbdl):
    """Same directions as 15 g (head forward, down, flexing; T1 forward, flexing), smaller peaks: the
    mean head flexion and forward excursion at 8 g lie below the 15 g mean, and the head flexion
    peaks later (the slower 8 g pulse)."""
    hx, hz, hr = (_nbdl_matrix(nbdl8, "head", c, NBDL8_RUNS) for c in ["x_disp_mm", "z_disp_mm", "y_rot_deg"])
    assert (hx.max(axis=0) > 150).all() and (hx.min(axis=0) > -1).all()
    assert (hz.min(axis=0) < -100).all()
    assert (hr.max(axis=0) > 50).all() and (hr.max(axis=0) < 95).all()
    for col in ("y_rot_deg", "x_disp_mm"):
        assert nbdl8["head"]["mean"][col].max() < nbdl["head"]["mean"][col].max(), col
    assert NBDL_T[nbdl8["head"]["mean"]["y_rot_deg"].argmax()] > NBDL_T[nbdl["head"]["mean"]["y_rot_deg"].argmax()] + 20
    t1a = _nbdl_matrix(nbdl8, "t1", "x_accel_g", NBDL8_RUNS)
    assert (t1a.min(axis=0) < -10).all() and (t1a.min(axis=0) > -30).all()  # g
    ha = _nbdl_matrix(nbdl8, "head", "x_accel_g", NBDL8_RUNS)
    assert (ha.min(axis=0) < -10).all() and (ha.max(axis=0) < 5).all()


def test_nbdl8g_head_angular_acceleration_is_rad_per_s2(nbdl8):
    from scipy.integrate import cumulative_trapezoid
    alpha = _nbdl_matrix(nbdl8, "head", "y_rot_accel_rad_per_s2", NBDL8_RUNS)
    angle = np.degrees(cumulative_trapezoid(cumulative_trapezoid(alpha, dx=0.5e-3, axis=0, initial=0.0),
                                            dx=0.5e-3, axis=0, initial=0.0))
    err = np.abs(angle - _nbdl_matrix(nbdl8, "head", "y_rot_deg", NBDL8_RUNS))[NBDL_T <= 150]
    assert err.max() < 1.5, err.max(axis=0)


def test_nbdl8g_sled_pulse_and_sled_axes(nbdl8):
    """T1 x_accel - (T1 x_disp)'' is one sled pulse for all 10 runs (rms spread < 2 g over 30-200 ms)
    with a 6-9.5 g deceleration plateau over 115-155 ms (nominal 8 g); the head accelerations are
    along the sled axes (rotating them by the head angle is >= 1.5x worse), as at 15 g."""
    a = _nbdl_matrix(nbdl8, "t1", "x_accel_g", NBDL8_RUNS)
    diff = _smooth(a) - _dd_g(_nbdl_matrix(nbdl8, "t1", "x_disp_mm", NBDL8_RUNS))
    sled = np.median(diff, axis=1)
    win = (NBDL_T >= 30) & (NBDL_T <= 200)
    assert np.all(np.sqrt(np.mean((diff - sled[:, None])[win] ** 2, axis=0)) < 2.0)
    assert -9.5 < np.median(sled[(NBDL_T >= 115) & (NBDL_T <= 155)]) < -6.0
    r = np.radians(_nbdl_matrix(nbdl8, "head", "y_rot_deg", NBDL8_RUNS))
    ax, az = (_smooth(_nbdl_matrix(nbdl8, "head", c, NBDL8_RUNS)) for c in ["x_accel_g", "z_accel_g"])
    ddx, ddz = (_dd_g(_nbdl_matrix(nbdl8, "head", c, NBDL8_RUNS)) for c in ["x_disp_mm", "z_disp_mm"])

    def rms(gx, gz):
        return float(np.sqrt(np.mean((gx - ddx - sled[:, None])[win] ** 2) + np.mean((gz - ddz)[win] ** 2)))
    for s in (+1, -1):
        assert rms(ax * np.cos(r) + s * az * np.sin(r), -s * ax * np.sin(r) + az * np.cos(r)) > 1.5 * rms(ax, az)


def test_nbdl8g_mean_and_sd_are_pointwise_statistics_of_the_runs(nbdl8):
    """Source values carry about 6 significant digits, the committed ones 6: mean and sample SD
    (ddof 1) agree within 3e-5 x the channel peak."""
    for body, cols in NBDL_COLUMNS.items():
        for col in cols:
            v = _nbdl_matrix(nbdl8, body, col, NBDL8_RUNS)
            mean, lo, hi = (nbdl8[body][s][col].to_numpy() for s in NBDL_STATS)
            tol = 3e-5 * np.abs(v).max() + 1e-9
            assert np.abs(v.mean(axis=1) - mean).max() < tol, (body, col)
            sd = v.std(axis=1, ddof=1)
            assert np.abs(mean - sd - lo).max() < 2 * tol and np.abs(mean + sd - hi).max() < 2 * tol, (body, col)


def test_nbdl8g_t1_rotation_read_as_radians_is_comparable_with_15g(nbdl8, nbdl):
    """The labelled ASSUMPTION of the curation (provenance t1_rotation_unit): the converted T1
    flexion peaks at 5-25 deg and at 0.1-0.4 of the head's peak, like 15 g (0.18-0.34); read as
    deg (the committed value / 57.3) it would be below 0.5 deg."""
    t1 = _nbdl_matrix(nbdl8, "t1", "y_rot_deg", NBDL8_RUNS).max(axis=0)
    head = _nbdl_matrix(nbdl8, "head", "y_rot_deg", NBDL8_RUNS).max(axis=0)
    assert ((t1 > 5) & (t1 < 25)).all() and ((t1 / head > 0.1) & (t1 / head < 0.4)).all()
    assert (np.radians(t1) < 0.5).all()
    assert "ASSUMPTION" in _provenance(NBDL8)["t1_rotation_unit"]["decision"]


@needs_shared
def test_nbdl8g_committed_values_match_source(nbdl8):
    src = SHARED / "reference_sources/arcgen_nbdl8g_matlab/csv"
    for body, name in [("head", "Head"), ("t1", "T1")]:
        chans = (["XAccel", "ZAccel", "YrotAccel", "XDisp", "ZDisp", "YrotDisp"] if body == "head"
                 else ["XAccel", "ZAccel", "XDisp", "ZDisp", "YrotDisp"])
        for col, chan in zip(NBDL_COLUMNS[body], chans):
            s = pd.read_csv(src / f"NBDL8g_{name}_{chan}.csv")
            a = pd.read_csv(src / f"NBDL8g_{name}_{chan}_PointWiseAvg.csv")
            ref = np.column_stack([s[NBDL8_RUNS].to_numpy(), a.iloc[:, 1:].to_numpy()])
            if (body, chan) == ("t1", "YrotDisp"):
                ref = np.degrees(ref)
            got = _nbdl_matrix(nbdl8, body, col, NBDL8_RUNS + NBDL_STATS)
            np.testing.assert_allclose(got, ref, rtol=5.01e-6, atol=1e-12, err_msg=f"{body} {col}")


def test_nbdl8g_zero_flags_list_every_exact_zero_run(nbdl8):
    flags = pd.read_csv(NBDL8 / "zero_flags.csv")
    assert not (flags.assessment == "suspect").any(), flags[flags.assessment == "suspect"]
    n = 0
    for body, cols in NBDL_COLUMNS.items():
        for col in cols:
            for s in NBDL8_RUNS:
                x = nbdl8[body][s][col].to_numpy()
                z = np.concatenate([[False], x == 0, [False]])
                starts = NBDL_T[np.flatnonzero(~z[:-1] & z[1:])]
                f = flags[(flags.body == body) & (flags.channel == col) & (flags.subject == s)]
                np.testing.assert_array_equal(np.sort(f.t_start_ms.to_numpy()), starts)
                n += len(starts)
    assert n == len(flags) == _provenance(NBDL8)["zero_check"]["rows_in_zero_flags_csv"]


# =============================================================================================
# SAFER catalogue: thoracic (Panjabi 1976, Wilke 2017) and lumbar (Yamamoto 1989,
# Demetropoulos 1998) segment data
# =============================================================================================
SAFER = SHARED / "reference_sources" / "saferhbm_validation"
THORACIC = [f"T{i}-T{i + 1}" for i in range(1, 12)]
LUMBAR = ["L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"]


def _documented_files_match(name: str) -> None:
    folder = RD / name
    assert {p.name for p in folder.glob("*.csv")} == set(_provenance(folder)["files"]), name


# ---- Panjabi 1976: thoracic axial flexibility ------------------------------------------------
@pytest.fixture(scope="module")
def p76() -> pd.DataFrame:
    return pd.read_csv(RD / "panjabi1976_thoracic_axial" / "axial_flexibility.csv")


def test_panjabi1976_layout(p76):
    _documented_files_match("panjabi1976_thoracic_axial")
    assert list(p76.columns) == ["level", "load", "fsu_index", "flexibility_mm_per_1000N",
                                 "displacement_at_160N_mm"]
    assert len(p76) == 22 and list(dict.fromkeys(p76.load)) == ["tension", "compression"]
    for load, g in p76.groupby("load"):
        assert list(g.level) == THORACIC and list(g.fsu_index) == list(range(1, 12)), load


def test_panjabi1976_displacement_at_160N_positive_and_consistent(p76):
    """Both flexibilities are positive magnitudes; the displacement at the 160 N test load is
    flexibility [mm per 1000 N] x 0.16 (to the rounding of the two columns) and sub-millimetre."""
    assert (p76.flexibility_mm_per_1000N > 0).all() and (p76.displacement_at_160N_mm > 0).all()
    np.testing.assert_allclose(p76.displacement_at_160N_mm, 0.16 * p76.flexibility_mm_per_1000N,
                               rtol=0, atol=0.16 * 0.5e-4 + 0.5e-5 + 1e-12)
    assert p76.displacement_at_160N_mm.max() < 0.5


def test_panjabi1976_tension_more_flexible_than_compression_except_t5t6(p76):
    """Data observation recorded in the provenance: tension flexibility exceeds compression
    flexibility at every level except T5-T6."""
    t = p76[p76.load == "tension"].set_index("level").flexibility_mm_per_1000N
    c = p76[p76.load == "compression"].set_index("level").flexibility_mm_per_1000N
    assert [lv for lv in THORACIC if not t[lv] > c[lv]] == ["T5-T6"]


@needs_shared
def test_panjabi1976_values_are_the_source_rounded(p76):
    src = SAFER / "Panjabi-1976-thoracic-spine" / "experiment_data"
    for load in ["tension", "compression"]:
        a = np.loadtxt(src / f"{load}_panjabi.csv", delimiter=",")
        g = p76[p76.load == load]
        np.testing.assert_array_equal(g.fsu_index.to_numpy(), a[:, 0])
        assert np.abs(g.flexibility_mm_per_1000N.to_numpy() - a[:, 1]).max() <= 0.5e-4 + 1e-12


# ---- Wilke 2017: thoracic axial rotation ----------------------------------------------------
WILKE = RD / "wilke2017_thoracic_axial_rotation"


@pytest.fixture(scope="module")
def wilke() -> pd.DataFrame:
    return pd.read_csv(WILKE / "loading_curves.csv")


@pytest.fixture(scope="module")
def wilke_summary() -> pd.DataFrame:
    return pd.read_csv(WILKE / "summary.csv").set_index("level")


def test_wilke_layout_and_summary(wilke, wilke_summary):
    _documented_files_match(WILKE.name)
    assert list(wilke.columns) == ["level", "point", "time_moment_s", "time_rotation_s", "moment_Nm",
                                   "rotation_deg"]
    assert list(dict.fromkeys(wilke.level)) == THORACIC and list(wilke_summary.index) == THORACIC
    for lv, g in wilke.groupby("level", sort=False):
        s = wilke_summary.loc[lv]
        assert list(g.point) == list(range(1, len(g) + 1)) and len(g) == s.points, lv
        assert (np.diff(g.time_moment_s) >= 0).all() and (np.diff(g.time_rotation_s) >= 0).all(), lv
        assert s.time_bases_identical == bool((g.time_moment_s == g.time_rotation_s).all()), lv
        tm, tr = g.time_moment_s.to_numpy(), g.time_rotation_s.to_numpy()
        assert s.rotation_time_scale == pytest.approx(tm @ tr / (tm @ tm), abs=2e-3), lv
        assert (s.moment_end_Nm, s.rotation_end_deg) == (g.moment_Nm.iloc[-1], g.rotation_deg.iloc[-1])
        # the end of loading is the peak moment and the peak rotation
        assert s.moment_max_Nm == g.moment_Nm.max() == s.moment_end_Nm, lv
        assert s.rotation_max_deg == g.rotation_deg.max() == s.rotation_end_deg, lv
    assert (~wilke_summary.time_bases_identical).sum() == 3  # T1-T2, T2-T3, T4-T5 (provenance)


def test_wilke_moment_and_rotation_share_sign_and_rise_together(wilke):
    """Moment and rotation have the same sign wherever the moment is >= 0.1 Nm; both rise over the
    loading (they fall below their running maximum by at most 0.05 Nm / 0.15 deg, the noise
    documented in the provenance), and the rotation rises with the moment: at 0.5, 2.5 and 5 Nm and
    at the end it increases strictly."""
    for lv, g in wilke.groupby("level", sort=False):
        m, r = g.moment_Nm.to_numpy(), g.rotation_deg.to_numpy()
        assert (r[m >= 0.1] > 0).all(), lv
        assert (np.maximum.accumulate(m) - m).max() <= 0.05, lv
        assert (np.maximum.accumulate(r) - r).max() <= 0.15, lv
        first = [r[np.argmax(m >= level)] for level in (0.5, 2.5, 5.0)] + [r[-1]]
        assert all(a < b for a, b in zip(first, first[1:])), (lv, first)


def test_wilke_rotation_at_end_of_loading_plausible(wilke_summary):
    """End of loading at 7.5 Nm (as digitised 7.35-7.53 Nm) with 2-8 deg of segmental axial
    rotation (one side): positive and of the size of thoracic axial ROM, not radians or both sides."""
    assert wilke_summary.moment_end_Nm.between(7.3, 7.6).all()
    assert wilke_summary.rotation_end_deg.between(2.0, 8.0).all()


# ---- Wilke 2017 abstract: thoracic range of motion at +-7.5 Nm, three planes -------------------
WILKE_ROM = RD / "wilke2017_thoracic_rom_abstract"


@pytest.fixture(scope="module")
def wilke_rom() -> pd.DataFrame:
    return pd.read_csv(WILKE_ROM / "ranges.csv")


def test_wilke_rom_layout_one_row_per_level_and_direction(wilke_rom):
    _documented_files_match(WILKE_ROM.name)
    assert list(wilke_rom.columns) == ["level", "direction", "moment_Nm", "stated_as", "stated_low_deg",
                                       "stated_high_deg", "band_low_deg", "band_high_deg", "one_direction_low_deg",
                                       "one_direction_high_deg", "span", "as_listed"]
    for direction in DIRECTIONS:
        assert list(wilke_rom[wilke_rom.direction == direction].level) == THORACIC, direction
    assert (wilke_rom.moment_Nm == 7.5).all()


def test_wilke_rom_values_and_bands_as_the_notes_state_them(wilke_rom):
    """notes/literature.md: flexion / extension T1-T2 14 deg (a value: band = rounding +-0.5 deg),
    T2-T3 ... T11-T12 a band 6-8 deg; lateral bending T1-T7 (T1-T2 ... T6-T7) 10-12 deg, T7-T12
    (T7-T8 ... T11-T12) 8-9 deg; axial rotation T1-T10 10-12 deg, T10-T12 7-8 deg. A band is the
    same for every level of its group; the one-direction columns are half the band (symmetric split)."""
    rows = wilke_rom.set_index(["level", "direction"])
    t1t2 = rows.loc[("T1-T2", "flexion_extension")]
    assert (t1t2.stated_as, t1t2.stated_low_deg, t1t2.stated_high_deg) == ("value", 14.0, 14.0)
    assert (t1t2.band_low_deg, t1t2.band_high_deg) == (13.5, 14.5)
    expected = {"flexion_extension": {lv: (6.0, 8.0) for lv in THORACIC[1:]},
                "lateral_bending": {**{lv: (10.0, 12.0) for lv in THORACIC[:6]}, **{lv: (8.0, 9.0) for lv in THORACIC[6:]}},
                "axial_rotation": {**{lv: (10.0, 12.0) for lv in THORACIC[:9]}, **{lv: (7.0, 8.0) for lv in THORACIC[9:]}}}
    for direction, bands in expected.items():
        for level, (low, high) in bands.items():
            r = rows.loc[(level, direction)]
            assert r.stated_as == "band" and (r.stated_low_deg, r.stated_high_deg) == (low, high), (level, direction)
            assert (r.band_low_deg, r.band_high_deg) == (low, high), (level, direction)
    assert np.allclose(wilke_rom.one_direction_low_deg, wilke_rom.band_low_deg / 2)
    assert np.allclose(wilke_rom.one_direction_high_deg, wilke_rom.band_high_deg / 2)


@needs_shared
def test_wilke_rom_phrases_are_verbatim_in_the_notes(wilke_rom):
    text = " ".join((SHARED / "notes" / "literature.md").read_text(encoding="utf-8").split())
    for phrase in wilke_rom.as_listed.unique():
        assert phrase in text, phrase
    assert _provenance(WILKE_ROM)["as_listed"]["text"] in text


def test_wilke_rom_axial_band_cross_check_with_the_curves(wilke_rom, wilke_summary):
    """The provenance's cross-check: the one-direction axial curves doubled against the abstract's
    axial band; the provenance states how many levels fall inside."""
    axial = wilke_rom[wilke_rom.direction == "axial_rotation"].set_index("level")
    doubled = 2 * wilke_summary.rotation_end_deg
    inside = ((doubled >= axial.stated_low_deg) & (doubled <= axial.stated_high_deg)).sum()
    assert f"{inside} of 11 levels fall inside" in _provenance(WILKE_ROM)["cross_check_with_axial_curves"][-1]


@needs_shared
def test_wilke_curves_are_the_source_rows_paired_by_row(wilke):
    src = SAFER / "Wilke-2017-thoracic-spine" / "experiment_data"
    for lv, g in wilke.groupby("level", sort=False):
        m = np.loadtxt(src / f"M_axial{lv}.txt", delimiter=",")
        r = np.loadtxt(src / f"gamma_axial{lv}.txt", delimiter=",")
        for col, ref in [("time_moment_s", m[:, 0]), ("moment_Nm", m[:, 1]),
                         ("time_rotation_s", r[:, 0]), ("rotation_deg", r[:, 1])]:
            assert np.abs(g[col].to_numpy() - ref).max() <= 1e-9, (lv, col)


# ---- Yamamoto 1989: lumbar moment-rotation --------------------------------------------------
@pytest.fixture(scope="module")
def yamamoto() -> pd.DataFrame:
    return pd.read_csv(RD / "yamamoto1989_lumbar_flexibility" / "flexibility.csv")


YAMAMOTO_BRANCHES = [("flexion_extension", "flexion", 1), ("flexion_extension", "extension", -1),
                     ("lateral_bending", "side_not_stated", 1), ("axial_rotation", "side_not_stated", 1)]


def test_yamamoto_layout_and_signs(yamamoto):
    """Each branch: moments 0, 2.5, 5, 7.5, 10 Nm (extension negative), rotation 0 at 0 Nm and of
    the sign of the moment otherwise."""
    _documented_files_match("yamamoto1989_lumbar_flexibility")
    assert list(yamamoto.columns) == ["level", "direction", "branch", "point", "moment_Nm",
                                      "rotation_deg"]
    assert len(yamamoto) == 100 and list(dict.fromkeys(yamamoto.level)) == LUMBAR
    for lv in LUMBAR:
        for direction, branch, sign in YAMAMOTO_BRANCHES:
            g = yamamoto[(yamamoto.level == lv) & (yamamoto.direction == direction)
                         & (yamamoto.branch == branch)]
            assert list(g.point) == [1, 2, 3, 4, 5], (lv, branch)
            assert list(g.moment_Nm) == [sign * x for x in (0.0, 2.5, 5.0, 7.5, 10.0)], (lv, branch)
            assert g.rotation_deg.iloc[0] == 0.0
            assert (np.sign(g.rotation_deg.iloc[1:]) == sign).all(), (lv, branch)


def test_yamamoto_rotation_grows_with_moment_except_documented_l1l2_step(yamamoto):
    """|rotation| does not decrease with |moment|, except at L1-L2 between 5 and 7.5 Nm in
    flexion (5.01 -> 4.95 deg) and extension (-3.71 -> -3.61 deg): the source says so (recorded in
    the provenance notes), so it is pinned here rather than asserted away; the dips are < 0.15 deg."""
    dips = []
    for (lv, direction, branch), g in yamamoto.groupby(["level", "direction", "branch"], sort=False):
        r = g.rotation_deg.abs().to_numpy()
        for i in np.flatnonzero(np.diff(r) < 0):
            dips.append((lv, branch, int(g.point.iloc[i]), float(r[i] - r[i + 1])))
    assert [d[:3] for d in dips] == [("L1-L2", "flexion", 3), ("L1-L2", "extension", 3)]
    assert all(d[3] < 0.15 for d in dips)
    notes = " ".join(_provenance(RD / "yamamoto1989_lumbar_flexibility")["notes"])
    assert "L1-L2 flexion: 5.01 deg at 5 Nm, 4.95 deg at 7.5 Nm" in notes


def test_yamamoto_at_10Nm_flexion_exceeds_extension_and_axial_rotation_smallest(yamamoto):
    """Data property: at 10 Nm, flexion > |extension| at every level, and axial rotation is the
    smallest of the four rotations (0.5-15 deg: degrees, one segment)."""
    at10 = yamamoto[yamamoto.point == 5]
    for lv in LUMBAR:
        g = at10[at10.level == lv].set_index(["direction", "branch"]).rotation_deg
        fl, ex = g[("flexion_extension", "flexion")], -g[("flexion_extension", "extension")]
        lb, ar = g[("lateral_bending", "side_not_stated")], g[("axial_rotation", "side_not_stated")]
        assert fl > ex, lv
        assert ar < min(fl, ex, lb), lv
        assert 0.5 < min(fl, ex, lb, ar) and max(fl, ex, lb, ar) < 15, lv


@needs_shared
def test_yamamoto_values_are_the_source(yamamoto):
    src = SAFER / "Yamamoto-1990-lumbar-spine" / "experiment_data"
    cols = {"flexion": "F", "extension": "E", "lateral_bending": "Lb", "axial_rotation": "Ar"}
    for lv, fname in zip(LUMBAR, ["L12", "L23", "L34", "L45", "L5S1"]):
        s = pd.read_csv(src / f"{fname}.csv", sep=";", encoding="utf-8-sig")
        for direction, branch, sign in YAMAMOTO_BRANCHES:
            g = yamamoto[(yamamoto.level == lv) & (yamamoto.direction == direction)
                         & (yamamoto.branch == branch)]
            c = cols[branch if direction == "flexion_extension" else direction]
            np.testing.assert_allclose(g.rotation_deg.to_numpy(), s[c + "x"].to_numpy(), atol=1e-9)
            np.testing.assert_allclose(g.moment_Nm.to_numpy(), sign * s[c + "y"].to_numpy(), atol=1e-9)


# ---- Demetropoulos 1998: lumbar spine per-specimen curves ------------------------------------
DEME = RD / "demetropoulos1998_lumbar"
DEME_FORCE = ["compression", "tension", "anterior_shear", "posterior_shear", "lateral_shear"]
DEME_MOMENT = ["flexion", "extension", "lateral_bending"]


@pytest.fixture(scope="module")
def deme() -> dict:
    fd = pd.read_csv(DEME / "force_displacement.csv")
    mr = pd.read_csv(DEME / "moment_rotation.csv")
    cases = pd.read_csv(DEME / "load_cases.csv", keep_default_na=False).set_index("load_case")
    return {"fd": fd, "mr": mr, "cases": cases}


def _deme_curves(deme):
    """(load_case, specimen, x, y) for every curve, x = displacement / rotation, y = force / moment."""
    for key, xc, yc in [("fd", "displacement_mm", "force_N"), ("mr", "rotation_deg", "moment_Nm")]:
        for (case, k), g in deme[key].groupby(["load_case", "specimen"], sort=False):
            yield case, k, g, g[xc].to_numpy(), g[yc].to_numpy()


def test_demetropoulos_layout_and_load_cases(deme):
    _documented_files_match(DEME.name)
    assert list(deme["fd"].columns) == ["load_case", "specimen", "point", "displacement_mm", "force_N"]
    assert list(deme["mr"].columns) == ["load_case", "specimen", "point", "rotation_deg", "moment_Nm"]
    assert list(dict.fromkeys(deme["fd"].load_case)) == DEME_FORCE
    assert list(dict.fromkeys(deme["mr"].load_case)) == DEME_MOMENT
    cases = deme["cases"]
    assert list(cases.index) == DEME_FORCE + DEME_MOMENT
    signs = {"compression": "-1", "tension": "1", "anterior_shear": "1", "posterior_shear": "-1",
             "lateral_shear": "", "flexion": "1", "extension": "-1", "lateral_bending": ""}
    assert {c: str(v) for c, v in cases.project_sign.items()} == signs
    assert dict(cases.project_component) == {"compression": "F_z", "tension": "F_z",
                                             "anterior_shear": "F_x", "posterior_shear": "F_x",
                                             "lateral_shear": "F_y", "flexion": "M_y",
                                             "extension": "M_y", "lateral_bending": "M_x"}
    per_case: dict[str, list] = {}
    for case, k, g, x, y in _deme_curves(deme):
        assert list(g.point) == list(range(1, len(g) + 1)), (case, k)
        per_case.setdefault(case, []).append((len(g), x.max(), y.max()))
    for case, rows in per_case.items():
        c = cases.loc[case]
        assert c.specimens == len(rows) and c.points == sum(r[0] for r in rows), case
        assert c.curve_max_x_min == pytest.approx(min(r[1] for r in rows), abs=1e-9)
        assert c.curve_max_x_max == pytest.approx(max(r[1] for r in rows), abs=1e-9)
        assert c.curve_max_y_min == pytest.approx(min(r[2] for r in rows), abs=1e-9)
        assert c.curve_max_y_max == pytest.approx(max(r[2] for r in rows), abs=1e-9)
    assert cases.specimens.to_dict() == {"compression": 9, "tension": 9, "anterior_shear": 7,
                                         "posterior_shear": 9, "lateral_shear": 8, "flexion": 9,
                                         "extension": 8, "lateral_bending": 9}


def test_demetropoulos_load_and_displacement_share_sign_and_rise(deme):
    """All values are magnitudes in the loading direction: beyond 1 mm / 1 deg the force / moment is
    positive (negative values only at the start, listed in the provenance); displacement never
    below -0.03 mm / deg and stepping back by at most 0.005 mm; each curve ends at its largest
    displacement, its peak load lies in the last 20 % of it, and the second half of the points
    carries more load on average than the first."""
    for case, k, g, x, y in _deme_curves(deme):
        assert (y[x >= 1.0] > 0).all(), (case, k)
        assert x.min() >= -0.03 and -np.diff(x).max() <= 0.005, (case, k)
        assert x[-1] == x.max() or x.max() - x[-1] <= 0.005, (case, k)
        assert x[np.argmax(y)] >= 0.8 * x.max(), (case, k)
        n = len(y) // 2
        assert y[n:].mean() > y[:n].mean(), (case, k)


@needs_shared
def test_demetropoulos_values_are_the_source_rounded(deme):
    src = SAFER / "Demetropoulus-1988-lumbar-spine" / "experiment_data"
    for case, k, g, x, y in _deme_curves(deme):
        s = pd.read_csv(src / f"{case}.csv", sep=";", encoding="utf-8-sig")
        ref = s[[f"D{k}", f"F{k}"]].dropna().to_numpy()
        assert len(ref) == len(g), (case, k)
        assert np.abs(x - ref[:, 0]).max() <= 0.5e-4 + 1e-9, (case, k)
        assert np.abs(y - ref[:, 1]).max() <= 0.5e-3 + 1e-9, (case, k)


# =============================================================================================
# Nightingale 2007: O-C2, C4-C5, C6-C7 flexion / extension to 3.5 Nm
# =============================================================================================
NIGHTINGALE = RD / "nightingale2007_cervical_flexibility"


@pytest.fixture(scope="module")
def nightingale() -> pd.DataFrame:
    return pd.read_csv(NIGHTINGALE / "flexibility.csv")


@needs_shared
def test_nightingale_derivation_reproduces_committed_values_within_rounding(derived, nightingale):
    fresh = pd.read_csv(derived / NIGHTINGALE.name / "flexibility.csv")
    assert list(fresh.columns) == list(nightingale.columns)
    assert (fresh[["segment", "direction", "step"]] == nightingale[["segment", "direction", "step"]]).all().all()
    numeric = [c for c in fresh.columns if c not in ("segment", "direction", "step")]
    # written with 3 decimals (1e-4 for the digitised moment): agreement to half a unit of the last digit
    np.testing.assert_allclose(fresh[numeric].to_numpy(), nightingale[numeric].to_numpy(), atol=6e-4)
    assert _provenance(derived / NIGHTINGALE.name) == _provenance(NIGHTINGALE)


@needs_shared
def test_nightingale_source_sha1_and_no_verbatim_copy():
    prov = _provenance(NIGHTINGALE)
    for entry in prov["source_files"]:
        assert _sha1(SHARED / entry["path"]) == entry["sha1"], entry["path"]
        assert all(_sha1(p) != entry["sha1"] for p in NIGHTINGALE.iterdir())


def test_nightingale_layout_and_signs(nightingale):
    _documented_files_match(NIGHTINGALE.name)
    assert len(nightingale) == 3 * 2 * 8
    for (segment, direction), g in nightingale.groupby(["segment", "direction"]):
        sign = 1.0 if direction == "flexion" else -1.0
        np.testing.assert_allclose(g["moment_Nm"].to_numpy(), sign * 0.5 * np.arange(8), atol=1e-12)
        # the digitised moments lie within 0.1 Nm of the nominal steps
        assert np.all(np.abs(g["digitised_moment_mean_Nm"] - g["moment_Nm"]) < 0.1), (segment, direction)
        loaded = g[g["step"] > 0]
        assert np.all(sign * loaded["mean_rotation_deg"] > 0), (segment, direction)
        assert np.all(g["lower_rotation_deg"] <= g["mean_rotation_deg"] + 1e-9)
        assert np.all(g["mean_rotation_deg"] <= g["upper_rotation_deg"] + 1e-9)
        np.testing.assert_allclose(g["sd_deg"], 0.5 * (g["upper_rotation_deg"] - g["lower_rotation_deg"]), atol=2e-3)


def test_nightingale_rotation_grows_with_moment_and_stiffens(nightingale):
    for (segment, direction), g in nightingale.groupby(["segment", "direction"]):
        magnitude = np.abs(g.sort_values("step")["mean_rotation_deg"].to_numpy())
        assert np.all(np.diff(magnitude[1:]) > 0), (segment, direction)
        # beyond the toe region the increments per 0.5 Nm shrink: the first exceeds the last
        increments = np.diff(magnitude)
        assert increments[1] > increments[-1], (segment, direction)


def test_nightingale_end_of_test_values_match_provenance_and_upper_spine_is_most_flexible(nightingale):
    end = nightingale[nightingale["step"] == 7].set_index(["segment", "direction"])
    listed = {tuple(m.group(1, 2)): float(m.group(3)) for m in
              (re.match(r"(\S+) (\w+): (-?[\d.]+) deg", s) for s in _provenance(NIGHTINGALE)["end_of_test_3p5Nm"])}
    assert set(listed) == set(end.index)
    for key, r in end.iterrows():
        assert listed[key] == pytest.approx(r["mean_rotation_deg"], abs=0.006), key  # 2 decimals there
    for direction in ("flexion", "extension"):
        oc2 = abs(end.loc[("O-C2", direction), "mean_rotation_deg"])
        assert oc2 > 2 * abs(end.loc[("C4-C5", direction), "mean_rotation_deg"])
        assert oc2 > 2 * abs(end.loc[("C6-C7", direction), "mean_rotation_deg"])
