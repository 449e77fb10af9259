"""Compare derived text files (CSV, YAML, plain text) number by number with a stated tolerance.

Floating-point results differ in their last digits between CPUs and BLAS kernels (OpenBLAS picks
its kernels by CPU), so a reproduction test must not compare derived files byte for byte. These
helpers parse every number out of the two texts, compare the numbers with a relative and an
absolute tolerance, and compare everything else (names, units, sources, hashes, layout) exactly:
a changed derivation still fails, a last-digit difference passes.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

# A number is a token standing alone: not part of a name such as 'C2-C3', 'fig03', 'T12' or a hex
# hash ('1bf4496f...'), nor of a version string such as '1.2.3'.
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?(?![\w.])")
PLACEHOLDER = "\u2063#\u2063"  # invisible separator around '#': cannot occur in the files compared


@dataclass(frozen=True)
class Tolerance:
    """Two numbers agree when |a - b| <= max(rel * max(|a|, |b|), abs) (as math.isclose)."""

    rel: float
    abs: float
    why: str = ""

    def agree(self, a: float, b: float) -> bool:
        return math.isclose(a, b, rel_tol=self.rel, abs_tol=self.abs)


DERIVED_TABLES = Tolerance(
    rel=2e-5, abs=1e-7,
    why="rel 2e-5: the derivation scripts write 6-7 significant digits, and a flip of the last one is "
        "up to 1e-5 relative; abs 1e-7 (m, kg, deg, kg m^2): the float32 resolution of the STL mesh "
        "coordinates (2^-24 x 0.6 m = 4e-8 m), below which no derived length is known, and far below "
        "any derived mass, inertia or angle; only round-off-level check values (fit residuals, "
        "symmetry checks of 1e-16 ... 1e-5) are that small, and their digits are noise between machines")


# A refit that lands elsewhere in a flat or non-smooth objective is equally valid when it fits as well:
# RMS errors agree within 0.02 (deg or mm), two units of the 0.01 to which the calibration sources
# print them, and 1/20 or less of the calibration errors themselves (0.4 ... 1.5 deg).
FIT_RMS_MARGIN = 0.02


def split_numbers(text: str) -> tuple[str, list[float]]:
    """The text with every number replaced by a placeholder, and the numbers in order."""
    numbers = [float(match.group()) for match in NUMBER.finditer(text)]
    return NUMBER.sub(PLACEHOLDER, text), numbers


def text_differences(actual: str, expected: str, tolerance: Tolerance, name: str = "text",
                     limit: int = 10) -> list[str]:
    """Human-readable differences (at most ``limit``) between two texts; empty when they agree."""
    actual_lines, expected_lines = actual.splitlines(), expected.splitlines()
    problems = []
    if len(actual_lines) != len(expected_lines):
        problems.append(f"{name}: {len(actual_lines)} lines, expected {len(expected_lines)}")
    for number, (new, old) in enumerate(zip(actual_lines, expected_lines), start=1):
        new_template, new_numbers = split_numbers(new)
        old_template, old_numbers = split_numbers(old)
        if new_template != old_template or len(new_numbers) != len(old_numbers):
            problems.append(f"{name}, line {number}: text differs\n  got:      {new}\n  expected: {old}")
        else:
            bad = [(a, b) for a, b in zip(new_numbers, old_numbers) if not tolerance.agree(a, b)]
            if bad:
                pairs = ", ".join(f"{a!r} vs {b!r}" for a, b in bad[:3])
                problems.append(f"{name}, line {number}: numbers differ beyond rel {tolerance.rel:g} / "
                                f"abs {tolerance.abs:g} ({pairs})\n  got:      {new}\n  expected: {old}")
        if len(problems) >= limit:
            break
    return problems


def assert_text_matches(actual: str, expected: str, tolerance: Tolerance, name: str = "text") -> None:
    problems = text_differences(actual, expected, tolerance, name)
    assert not problems, "\n".join(problems)


def assert_files_match(actual: Path, expected: Path, tolerance: Tolerance) -> None:
    """``actual`` (a fresh derivation) agrees with ``expected`` (the committed file): same text,
    numbers within ``tolerance``. The message names the file and line of every difference."""
    assert Path(actual).is_file(), f"{actual} was not written"
    assert_text_matches(Path(actual).read_text(encoding="utf-8"), Path(expected).read_text(encoding="utf-8"),
                        tolerance, name=str(expected))
