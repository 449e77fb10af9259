"""Constitutive laws: passive tissues (discs, ligaments, facets, articulations, contacts), the Hill-type muscle, muscle paths. Pure functions, no Exudyn."""
