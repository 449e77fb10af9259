"""spine_model: an open multibody model of the human cervical spine for whiplash studies.

The package is importable without Snakemake. Submodules:

- ``laws``: constitutive laws (ligament, disc bushing, upper-cervical articulation), pure functions.
- ``parameters``: model tables (data with units and sources), overrides, validation.
- ``builder``: builds the Exudyn multibody system from a resolved model.
- ``pulses``: T1 acceleration pulses (triangular, CSV).
- ``cases``: case definitions and runners producing the results contract.
"""

__version__ = "0.1.0"

G_STANDARD = 9.81
"""Gravity / pulse unit used throughout: 1 g = 9.81 m/s^2 (the paper uses 9.8 m/s^2)."""
