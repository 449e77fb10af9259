"""The Exudyn multibody system: building it from a resolved model, muscles as loads, solving, outputs."""
