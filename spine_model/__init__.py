"""spine_model: an open multibody model of the human spine for whiplash studies.

The package is importable without Snakemake. Submodules:

- ``laws``: constitutive laws (ligament, disc bushing, upper-cervical articulation), pure functions.
- ``parameters``: model tables (data with units and sources), overrides, validation.
- ``builder``: builds the Exudyn multibody system from a resolved model.
- ``pulses``: T1 acceleration pulses (triangular, CSV).
- ``cases``: case definitions and runners producing the results contract (whiplash, segment,
  flexibility, NBDL frontal, lateral, vertical loading).
- ``muscle``, ``muscle_paths``, ``musculature``: the Hill-type muscle law and the HYOID muscle set
  as model loads (states passive / active).
- ``nbdl``, ``signals``, ``rating``: NBDL inputs and comparisons, SAE J211 filtering, ISO 18571.
- ``whole_spine``, ``calibration_thoracolumbar``: the whole-spine cases and segment calibration.
- ``pipeline``, ``validation``, ``figures``, ``reporting``: case writers, validation rows, figures and
  report fragments used by the Snakemake workflow.
"""

__version__ = "0.1.0"

from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
"""The repository root (the checkout this package sits in): where results/, reference_data/ and
workflow/ are found by default. Defined here only; every module that needs it imports it."""

PACKAGE = Path(__file__).resolve().parent
"""The package directory."""

G_STANDARD = 9.81
"""Gravity / pulse unit used throughout: 1 g = 9.81 m/s^2 (the paper uses 9.8 m/s^2)."""
