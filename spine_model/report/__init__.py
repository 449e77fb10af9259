"""Figures and report inputs (read results, draw, write fragments)."""
