"""Validation: rows against experiments, ISO/TS 18571 rating, injury criteria."""
