"""The cases: the registry built from the config, one module per case family, the case writer."""
