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
import yaml

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:  # importable without an installed package or a conftest
    sys.path.insert(0, str(REPO))

from spine_model.laws import ligament_elastic_force  # noqa: E402
SHARED = REPO.parent / "shared"
RD = REPO / "reference_data"
SCRIPT = REPO / "scripts" / "derive_reference_data.py"

#: folders written by scripts/derive_reference_data.py
DERIVED_DATASETS = [
    "panjabi2001_cervical_flexibility",
    "panjabi2001_abstract",
    "moroney1988_segment_loads",
    "mattucci2015_ligaments",
    "paper_table1",
    "paper_findings",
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
    res = subprocess.run([sys.executable, str(SCRIPT), "--shared", str(SHARED), "--out", str(out)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    return out


@needs_shared
def test_derivation_reproduces_committed_files_byte_for_byte(derived):
    for name in DERIVED_DATASETS:
        new = sorted(p.name for p in (derived / name).iterdir())
        committed = sorted(p.name for p in (RD / name).iterdir())
        assert new == committed, f"{name}: derived files {new} != committed {committed}"
        for fname in new:
            a, b = (derived / name / fname).read_bytes(), (RD / name / fname).read_bytes()
            assert a == b, f"{name}/{fname} differs from a fresh derivation: rerun the script"


@needs_shared
def test_rerun_is_deterministic(derived, tmp_path):
    subprocess.run([sys.executable, str(SCRIPT), "--shared", str(SHARED), "--out", str(tmp_path)],
                   check=True, capture_output=True, timeout=120)
    for name in DERIVED_DATASETS:
        for p in (derived / name).iterdir():
            assert p.read_bytes() == (tmp_path / name / p.name).read_bytes(), f"{name}/{p.name}"


def test_script_refuses_missing_shared(tmp_path):
    res = subprocess.run([sys.executable, str(SCRIPT), "--shared", str(tmp_path / "nope"),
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
    text = SCRIPT.read_text(encoding="utf-8")
    for name in DERIVED_DATASETS:
        fn = _provenance(RD / name)["derivation_function"]
        assert re.search(rf"^def {fn}\(", text, re.M), f"{name}: {fn} not in {SCRIPT.name}"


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
    """The law (spine_model.laws) with the committed parameters reproduces its mean corridor.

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
        assert (derived / NBDL.name / fname).read_bytes() == (NBDL / fname).read_bytes(), fname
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
