"""The model as data: topology, parameter tables with units and sources (data/), resolved models."""
