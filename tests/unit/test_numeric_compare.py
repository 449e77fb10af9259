"""The file comparison of the reproduction tests: last-digit differences pass, real changes fail."""
import re

import pytest

from numeric_compare import DERIVED_TABLES, Tolerance, assert_files_match, split_numbers, text_differences
from spine_model.model.parameters import DATA_DIR

PROVENANCE = DATA_DIR / "thoracolumbar_provenance.yaml"


def test_numbers_are_tokens_not_parts_of_names_or_hashes():
    template, numbers = split_numbers("C2-C3, fig03 T12-L1 1bf4496f v1.2.3 -0.5 1.0e+6 .25 7 3.788e-05")
    assert numbers == [-0.5, 1.0e6, 0.25, 7.0, 3.788e-05]
    assert "C2-C3" in template and "fig03" in template and "1bf4496f" in template and "v1.2.3" in template


@pytest.mark.parametrize("actual, expected", [
    # differences measured between OpenBLAS kernels (OPENBLAS_CORETYPE=Prescott vs Haswell) on this
    # machine, in thoracolumbar_provenance.yaml / thoracolumbar_muscle_provenance.yaml
    ("symmetrised_vs_raw_normal_deg: 3.79e-05", "symmetrised_vs_raw_normal_deg: 3.788e-05"),
    ("site_offset_from_vertebra_vs_mjcf_max_m: 4.37e-16", "site_offset_from_vertebra_vs_mjcf_max_m: 3.79e-16"),
    # a flip of the last of 6 significant digits
    ("T2,1.16718,0.0422037", "T2,1.16717,0.0422036"),
])
def test_last_digit_differences_pass(actual, expected):
    assert text_differences(actual, expected, DERIVED_TABLES) == []


@pytest.mark.parametrize("actual, expected, what", [
    ("T2,1.16732,0.0422037", "T2,1.16718,0.0422037", "numbers differ"),      # mass moved by 1.2e-4
    ("T2,1.16718,0.0423037", "T2,1.16718,0.0422037", "numbers differ"),      # CG moved by 0.1 mm
    ("ligament: C2-C3", "ligament: C3-C4", "text differs"),                   # a name, not a number
    ("sha1: 506a1c7f34145a35", "sha1: d3e1f06e73823721", "text differs"),   # a source changed
    ("a,1,2", "a,1", "text differs"),                                         # a column more
    ("x: 1\ny: 2", "x: 1", "lines"),                                          # a line more
])
def test_real_changes_fail(actual, expected, what):
    problems = text_differences(actual, expected, DERIVED_TABLES, name="f.csv")
    assert problems and what in problems[0] and problems[0].startswith("f.csv")


def _perturb_last_digit(text: str) -> str:
    """Every number written with 6 or more significant digits changed by one unit in its last digit."""
    def change(match):
        token = match.group()
        mantissa, _, exponent = token.partition("e") if "e" in token else token.partition("E")
        digits = re.sub(r"\D", "", mantissa).lstrip("0")
        if len(digits) < 6 or not mantissa[-1].isdigit():
            return token
        last = int(mantissa[-1])
        return mantissa[:-1] + str(last + 1 if last < 9 else last - 1) + (("e" + exponent) if exponent else "")
    return re.sub(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?(?![\w.])", change, text)


def test_committed_provenance_passes_with_last_digits_changed_and_fails_with_a_real_change(tmp_path):
    text = PROVENANCE.read_text(encoding="utf-8")
    perturbed = _perturb_last_digit(text)
    assert perturbed != text
    changed = tmp_path / PROVENANCE.name
    changed.write_text(perturbed, encoding="utf-8")
    assert_files_match(changed, PROVENANCE, DERIVED_TABLES)
    # the registration scale moved in its 4th significant digit: a real change of the derivation
    assert "\n  scale: 1.149425\n" in text, "the committed registration scale changed: update this test"
    changed.write_text(text.replace("\n  scale: 1.149425\n", "\n  scale: 1.149725\n", 1), encoding="utf-8")
    with pytest.raises(AssertionError, match=r"line \d+: numbers differ"):
        assert_files_match(changed, PROVENANCE, DERIVED_TABLES)


def test_tolerance_is_relative_with_an_absolute_floor():
    tolerance = Tolerance(rel=1e-3, abs=1e-6)
    assert tolerance.agree(1000.0, 1000.9) and not tolerance.agree(1000.0, 1001.1)
    assert tolerance.agree(0.0, 9e-7) and not tolerance.agree(0.0, 2e-6)
