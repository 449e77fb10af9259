"""Studies over many runs: the uncertainty sweep."""
