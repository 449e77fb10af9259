"""Derivations: how every data table of the model (spine_model/model/data) and every curated
reference data set (reference_data/) is made from the raw public sources in ../shared.

One module per source, each runnable as ``python -m derivation.<module>`` (see its --help); the
shared command line, default folders and file writing are in :mod:`derivation.common`. The tests
check that each derivation reproduces the committed files.
"""
