"""Uncertainty sweeps (spine_model.studies.uncertainty): range table, design, batches with failures,
bands and sensitivity indices (on the Ishigami function, whose Sobol indices are known)."""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spine_model import REPO
from spine_model.studies import uncertainty as U
from spine_model.cases.registry import CaseRegistry
from spine_model.cases.config import ConfigError, load_config, validate_config
from spine_model.model.parameters import DATA_DIR, read_parameter_table, resolve_model
from spine_model.mbs.simulate import SimulationError

# thoracolumbar / seat / trunk assumptions: not in the cervical model the sweeps run
NOT_CERVICAL = re.compile(r"^(disc\.thoracolumbar|thoracic\.|trunk\.|seat\.|ligament\.thoracolumbar|facet\.thoracolumbar)")


@pytest.fixture(scope="module")
def model():
    return resolve_model()


@pytest.fixture(scope="module")
def variables(model):
    return U.read_ranges(U.RANGES_FILE, model)


def _table_text(tmp_path, rows: list[str]) -> Path:
    path = tmp_path / "ranges.csv"
    path.write_text("name,parameters,kind,low,high,distribution,source\n" + "\n".join(rows) + "\n")
    return path


# ---------------------------------------------------------------------------------------------
# The range table
# ---------------------------------------------------------------------------------------------
def test_every_cervical_assumption_is_sampled_or_its_omission_stated(variables):
    """Each ASSUMPTION-labelled parameter of parameters.csv that acts in the cervical cases is a
    sampled variable or named in the table's 'Not sampled' comment; 8-20 variables."""
    assert 8 <= len(variables) <= 20
    sampled = {p for v in variables for p in v.parameters}
    comment = "".join(line for line in U.RANGES_FILE.read_text().splitlines() if line.startswith("#"))
    assumptions = [name for name, p in read_parameter_table(DATA_DIR / "parameters.csv").items()
                   if "assumption" in p.source.lower() and not NOT_CERVICAL.match(name)]
    assert len(assumptions) >= 8
    missing = [name for name in assumptions if name not in sampled and name not in comment]
    assert not missing, f"ASSUMPTION parameters neither sampled nor stated as left out: {missing}"


def test_every_range_has_a_source_or_says_it_is_a_choice(variables):
    for v in variables:
        assert v.source, v.name
        data = any(key in v.source for key in ("reference_data/", "Panjabi", "Mattucci", "Nightingale"))
        assert data or "ASSUMPTION range" in v.source, f"{v.name}: neither a data source nor a stated choice"


def test_data_derived_ranges_are_those_of_the_reference_data(variables):
    """The rows that cite data hold the numbers spine_model.studies.uncertainty.derived_ranges recomputes
    (4 significant digits in the table: 0.1 % tolerance)."""
    derived = U.derived_ranges(REPO)
    by_name = {v.name: v for v in variables}
    assert set(derived) <= set(by_name)
    for name, (low, high) in derived.items():
        assert by_name[name].low == pytest.approx(low, rel=1e-3), name
        assert by_name[name].high == pytest.approx(high, rel=1e-3), name
    # and the nominal values lie inside their data-derived ranges
    nominal = resolve_model()
    for name, variable in by_name.items():
        if variable.kind == "value" and name in derived:
            for parameter in variable.parameters:
                assert variable.low <= nominal.value(parameter) <= variable.high, parameter


@pytest.mark.parametrize("row, message", [
    ("disc.k_shearx,,value,1e4,2e4,uniform,x", "unknown model parameter 'disc.k_shearx'; did you mean disc.k_shear_x"),
    ("facet.stiffness,,value,1e3,1e7,uniform,x", r"outside its allowed range \[10000, 1e\+08\]"),
    ("g,facet.C2-C3.gap;facet.C3-C4.gap,factor,0.5,20,uniform,x", "the range of 'facet.C2-C3.gap'"),
    ("facet.stiffness,,value,2e6,1e6,uniform,x", "expected finite low < high"),
    ("facet.stiffness,,value,1e6,2e6,normal,x", "field 'distribution'"),
    ("bony_contact.extra_gap,,value,0,0.001,loguniform,x", "loguniform range needs low > 0"),
    ("facet.stiffness,,value,1e6,2e6,uniform,", "needs a source"),
])
def test_bad_range_tables_are_rejected_with_the_row_and_field(tmp_path, model, row, message):
    with pytest.raises(U.UncertaintyError, match=message) as error:
        U.read_ranges(_table_text(tmp_path, [row]), model)
    assert "data row 1" in str(error.value)


def test_a_parameter_in_two_rows_is_rejected(tmp_path, model):
    path = _table_text(tmp_path, ["facet.stiffness,,value,1e6,2e6,uniform,x",
                                  "both,facet.stiffness;facet.toe_closure,factor,0.9,1.1,uniform,x"])
    with pytest.raises(U.UncertaintyError, match="'facet.stiffness' is already sampled by 'facet.stiffness'"):
        U.read_ranges(path, model)


def test_factor_variables_scale_the_nominal_values_of_their_group(variables, model):
    gaps = next(v for v in variables if v.name == "calibrated.facet_gap")
    overrides = gaps.overrides(2.0, model)
    assert len(overrides) == 6
    for name, value in overrides.items():
        assert value == pytest.approx(2.0 * model.value(name), rel=1e-12)


# ---------------------------------------------------------------------------------------------
# Design
# ---------------------------------------------------------------------------------------------
def test_latin_hypercube_spans_every_range_one_sample_per_stratum(variables):
    n = 64
    table = U.sample_table({"method": "lhs", "samples": n, "seed": 3}, variables)
    assert len(table) == n + 1 and table["role"].iloc[0] == "nominal" and table.iloc[0, 2:].isna().all()
    design = table[table["role"] == "design"]
    unit = U.unit_coordinates(design, variables)
    assert np.all((unit >= 0) & (unit <= 1))
    for j, v in enumerate(variables):
        values = design[v.name].to_numpy()
        assert v.low <= values.min() and values.max() <= v.high
        # LHS: each of the n equal-probability strata holds exactly one sample
        assert sorted(np.floor(unit[:, j] * n).astype(int)) == list(range(n)), v.name
        # and the sample reaches the ends of the range: within one stratum of each
        assert unit[:, j].min() < 1.0 / n and unit[:, j].max() > 1.0 - 1.0 / n


def test_sobol_design_has_n_times_d_plus_2_rows_within_the_ranges(variables):
    n = 8
    table = U.sample_table({"method": "sobol", "samples": n, "seed": 1}, variables)
    assert len(table) - 1 == n * (len(variables) + 2) == U.design_size("sobol", n, len(variables))
    unit = U.unit_coordinates(table.iloc[1:], variables)
    assert np.all((unit >= 0) & (unit <= 1))
    assert U.batch_count("sobol", n, len(variables), 16) == math.ceil((n * (len(variables) + 2) + 1) / 16)


def test_a_thousand_samples_are_designed(variables):
    table = U.sample_table({"method": "lhs", "samples": 1000, "seed": 1}, variables)
    assert len(table) == 1001 and U.batch_count("lhs", 1000, len(variables), 16) == 63


# ---------------------------------------------------------------------------------------------
# Indices and bands on analytic functions
# ---------------------------------------------------------------------------------------------
ISHIGAMI_S1 = np.array([0.3139, 0.4424, 0.0])  # Ishigami & Homma 1990, a = 7, b = 0.1 (analytic)
ISHIGAMI_ST = np.array([0.5576, 0.4424, 0.2437])


def _ishigami_variables():
    return [U.UncertainVariable(f"x{i}", (f"x{i}",), "value", -math.pi, math.pi, "uniform", "test") for i in (1, 2, 3)]


def _ishigami(values: np.ndarray) -> np.ndarray:
    x1, x2, x3 = values.T
    return np.sin(x1) + 7.0 * np.sin(x2) ** 2 + 0.1 * x3 ** 4 * np.sin(x1)


def _ishigami_indices(method: str, samples: int, seed: int, failed=()):
    """(indices table, S1 array, ST array or None) of the Ishigami function from a design of ``method``."""
    variables = _ishigami_variables()
    table = U.sample_table({"method": method, "samples": samples, "seed": seed}, variables)
    design = table[table["role"] == "design"]
    y = _ishigami(design[["x1", "x2", "x3"]].to_numpy())
    ok = np.ones(len(y), bool)
    ok[list(failed)] = False
    indices = U.sensitivity_indices(method, variables, U.unit_coordinates(design, variables), y, ok, seed=seed)
    s1, st = (indices[indices["index"] == i].set_index("parameter")["value"].to_numpy() for i in ("S1", "ST"))
    return indices, s1, st


def test_sobol_indices_of_the_ishigami_function_match_the_analytic_values():
    _, s1, st = _ishigami_indices("sobol", 2048, 2)
    np.testing.assert_allclose(s1, ISHIGAMI_S1, atol=0.05)
    np.testing.assert_allclose(st, ISHIGAMI_ST, atol=0.05)


def test_rbd_fast_first_order_indices_of_the_ishigami_function_from_a_latin_hypercube():
    indices, s1, st = _ishigami_indices("lhs", 2000, 4)
    np.testing.assert_allclose(s1, ISHIGAMI_S1, atol=0.06)
    assert len(st) == 0  # RBD-FAST gives no total indices
    ranking = U.rank_parameters(indices.assign(output="NIC_max"), _ishigami_variables(), "S1")
    assert list(ranking["parameter"][:2]) == ["x2", "x1"]


def test_failed_sobol_blocks_are_left_out_of_the_indices():
    indices, _, st = _ishigami_indices("sobol", 1024, 2, failed=(3, 700))  # their blocks of D + 2 rows go
    assert set(indices["n"]) == {1024 - 2}
    np.testing.assert_allclose(st, ISHIGAMI_ST, atol=0.06)


def test_bands_are_the_percentiles_and_contain_the_nominal_of_a_monotone_output():
    x = np.linspace(0.0, 1.0, 101)
    low, mid, high = U.bands(np.exp(x)[:, None])  # a monotone output of one uniform variable
    assert low[0] == pytest.approx(np.exp(0.05)) and high[0] == pytest.approx(np.exp(0.95))
    assert mid[0] == pytest.approx(np.exp(0.5))
    assert low[0] <= np.exp(0.5) <= high[0]  # the nominal (median input) inside
    with_nan = np.vstack([np.exp(x)[:, None], [[np.nan]]])  # a failed sample is ignored, not a zero
    assert U.bands(with_nan)[0][0] == pytest.approx(low[0])


# ---------------------------------------------------------------------------------------------
# Batches and aggregation (a stand-in simulation: no Exudyn)
# ---------------------------------------------------------------------------------------------
def _config(**settings) -> dict:
    config = load_config(REPO / "config" / "config.yaml")
    config["uncertainty"].update(settings)
    return config


def _fake_simulate(config, case, model, root):
    """Head kinematics scaled by the sampled facet stiffness; fails above 8e6 N/m."""
    stiffness = model.value("facet.stiffness")
    if stiffness > 8.0e6:
        raise SimulationError(f"stand-in divergence at facet.stiffness = {stiffness:g}")
    t = np.arange(0.0, 300.5, 0.5)
    scale = (stiffness / 5.0e6) ** -0.5
    series = pd.DataFrame({"time_ms": t, "t1_accel_g": 8.5 * np.clip(1 - abs(t - 52.5) / 52.5, 0, None),
                           "head_rotation_deg": -100 * scale * np.sin(np.pi * t / 300) ** 2,
                           "head_x_mm": -200 * scale * np.sin(np.pi * t / 300), "head_z_mm": -50 * scale * t / 300})
    metrics = pd.DataFrame([{"metric": "peak_head_extension_deg", "value": 100 * scale, "unit": "deg"},
                            {"metric": "min_head_x_mm", "value": -200 * scale, "unit": "mm"}])
    return series, metrics


def _fake_sweep(root: Path, samples: int = 24, batch_size: int = 10, method: str = "lhs"):
    """A sweep of the stand-in simulation into ``root``/results/uncertainty (design, batches, aggregate)."""
    config = _config(samples=samples, batch_size=batch_size, cases=["whiplash_8.5g_none"], method=method)
    out = root / "results" / "uncertainty"
    table = U.write_design(config, out)
    case = CaseRegistry(config)["whiplash_8.5g_none"]
    batches = U.batch_count(method, samples, U.variable_count(U.RANGES_FILE), batch_size)
    work = root / "batches"
    for b in range(batches):
        U.run_batch(config, case.as_dict(), out / "samples.csv", b, work / f"{b}.csv", work / f"{b}.npz",
                    simulate=_fake_simulate)
    result = U.aggregate(config, case.name, out / "samples.csv", out / "design.yaml",
                         [work / f"{b}.csv" for b in range(batches)], [work / f"{b}.npz" for b in range(batches)],
                         out / case.name)
    return table, batches, result, out / case.name


def test_a_sweep_records_and_counts_every_failed_sample(tmp_path):
    samples, batches, result, agg = _fake_sweep(tmp_path)
    assert len(samples) == 25 and batches == 3
    outputs = pd.read_csv(agg / "outputs.csv")
    expected_failures = int((samples["facet.stiffness"] > 8.0e6).sum())
    assert expected_failures > 0
    assert len(outputs) == 25 and list(outputs["sample"]) == list(range(25))
    failed = outputs[outputs["status"] == "failed"]
    assert len(failed) == expected_failures
    assert failed["message"].str.contains("SimulationError: stand-in divergence").all()
    assert failed["peak_head_extension_deg"].isna().all()  # no plausible number for a failed run
    summary = result["summary"].iloc[0]
    assert summary["failed"] == expected_failures and summary["runs"] == 24
    assert summary["failure_fraction"] == pytest.approx(expected_failures / 24)
    bands = result["bands"].set_index("output")
    row = bands.loc["peak_head_extension_deg"]
    assert row["n_ok"] == 24 - expected_failures
    assert row["p05"] <= row["nominal"] <= row["p95"]  # monotone in one variable: the nominal is inside
    assert "NIC_max" in bands.index and bands.loc["NIC_max", "group"] == "injury"
    series = pd.read_csv(agg / "bands_timeseries.csv")
    assert set(series["channel"]) == set(U.CHANNELS)
    head = series[series["channel"] == "head_x_mm"]
    assert (head["p05"] <= head["p95"] + 1e-12).all()
    ranking = result["ranking"]
    assert ranking["parameter"].iloc[0] == "facet.stiffness"  # the only variable the stand-in reads


@pytest.mark.slow
def test_a_sobol_sweep_gives_total_indices_and_leaves_out_the_blocks_of_failed_runs(tmp_path):
    samples, _, result, agg = _fake_sweep(tmp_path, samples=16, batch_size=200, method="sobol")
    d = U.variable_count(U.RANGES_FILE)
    assert len(samples) == 16 * (d + 2) + 1
    indices = pd.read_csv(agg / "indices.csv")
    design = samples[samples["role"] == "design"].reset_index(drop=True)
    failed_blocks = {i // (d + 2) for i in design.index[design["facet.stiffness"] > 8.0e6]}
    assert set(indices["n"]) == {16 - len(failed_blocks)} and 0 < len(failed_blocks) < 16
    st = indices[(indices["index"] == "ST") & (indices["output"] == "peak_head_extension_deg")].set_index("parameter")
    assert st["value"].idxmax() == "facet.stiffness"  # the only variable the stand-in reads
    assert result["ranking"]["parameter"].iloc[0] == "facet.stiffness" and result["ranking"]["index"].iloc[0] == "ST"


def test_the_chapter_fragment_shows_the_sweep_or_says_it_is_missing(tmp_path):
    from spine_model.report import numbers as N
    from spine_model.report.uncertainty_figures import write_fragment, write_figures
    assert not write_fragment(tmp_path / "results", tmp_path / "generated")
    assert "not available in this run" in (tmp_path / "generated/uncertainty/cases.md").read_text()
    _, _, result, _ = _fake_sweep(tmp_path, samples=16, batch_size=17)
    write_figures(["whiplash_8.5g_none"], tmp_path / "results", tmp_path / "results/figures")
    assert write_fragment(tmp_path / "results", tmp_path / "generated")
    text = (tmp_path / "generated/uncertainty/cases.md").read_text()
    assert "## whiplash_8.5g_none" in text and "_generated/uncertainty/uncertainty_bands_whiplash_8.5g_none.png" in text
    assert (tmp_path / "generated/uncertainty/uncertainty_indices_whiplash_8.5g_none.png").is_file()
    failed = int(result["summary"]["failed"].iloc[0])
    assert f"**{failed} failed**" in text
    numbers = N.quoted_numbers(tmp_path / "results")
    assert numbers["unc_w85_failures"].text.startswith(f"{failed} of 16 (")
    assert "`facet.stiffness`" in numbers["unc_w85_top3"].text.split(",")[0]
    assert numbers["unc_nbdl_failures"].text == N.NOT_AVAILABLE  # not swept here


def test_a_batch_rejects_an_out_of_range_sample_before_running(tmp_path):
    config = _config(samples=4, batch_size=5)
    out = tmp_path / "u"
    samples = U.write_design(config, out)
    samples.loc[1, "facet.stiffness"] = 1e9  # above the allowed 1e8 N/m
    samples.to_csv(out / "samples.csv", index=False)
    calls = []
    with pytest.raises(Exception, match="facet.stiffness"):
        U.run_batch(config, CaseRegistry(config)["whiplash_8.5g_none"].as_dict(), out / "samples.csv", 0,
                    out / "0.csv", out / "0.npz", simulate=lambda *a: calls.append(a))
    assert not calls and not (out / "0.csv").exists()


# ---------------------------------------------------------------------------------------------
# Configuration
# ---------------------------------------------------------------------------------------------
def test_unknown_or_unsupported_cases_name_the_config_key():
    config = _config(cases=["whiplash_8.5g_none", "whiplash_8.5g_nnoe"])
    with pytest.raises(ConfigError, match=r"config key 'uncertainty.cases.1': 'whiplash_8.5g_nnoe' is not a case"):
        U.check_cases(config, CaseRegistry(config))
    config = _config(cases=["segment_C3C4_flexion"])
    with pytest.raises(ConfigError, match="family 'segment'"):
        U.check_cases(config, CaseRegistry(config))


def test_a_pulse_case_of_another_run_is_skipped_with_a_warning():
    """The default sweep case whiplash_8.5g_none must not break a run with other pulses: a
    triangular-pulse case whose peak is not in whiplash.peaks_g is skipped, loudly."""
    from spine_model.logs import LoudWarning
    config = _config(cases=["whiplash_9g_none", "whiplash_8.5g_none"])
    with pytest.warns(LoudWarning, match=r"uncertainty.cases.0.*'whiplash_9g_none' is not in this run's whiplash.peaks_g"):
        cases = U.check_cases(config, CaseRegistry(config))
    assert [case.name for case in cases] == ["whiplash_8.5g_none"]


@pytest.mark.parametrize("settings, key", [({"method": "morris"}, "uncertainty.method"),
                                           ({"samples": 1}, "uncertainty.samples"),
                                           ({"batch_size": 0}, "uncertainty.batch_size"),
                                           ({"sample": 4}, "uncertainty")])
def test_bad_uncertainty_settings_name_the_key(settings, key):
    config = load_config(REPO / "config" / "config.yaml")
    config["uncertainty"].update(settings)
    with pytest.raises(ConfigError, match=re.escape(key)):
        validate_config(config)


def test_the_test_config_runs_a_tiny_sweep_of_one_case():
    import yaml
    test = yaml.safe_load((REPO / ".test/config/config.yaml").read_text())["uncertainty"]
    assert test["samples"] <= 8 and len(test["cases"]) == 1
