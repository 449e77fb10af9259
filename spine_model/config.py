"""Pipeline configuration: YAML validated against ``workflow/schemas/config.schema.yaml``.

Errors name the file, the key path and what was expected; defaults from the schema are filled in.
"""
from __future__ import annotations

import copy
from pathlib import Path

import jsonschema
import yaml

REPO = Path(__file__).resolve().parent.parent
SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"


class ConfigError(ValueError):
    """The configuration is invalid; the message names file, key and expectation."""


def _fill_defaults(schema: dict, data):
    if schema.get("type") == "object" and isinstance(data, dict):
        for key, sub in schema.get("properties", {}).items():
            if key not in data and "default" in sub:
                data[key] = copy.deepcopy(sub["default"])
            if key in data:
                data[key] = _fill_defaults(sub, data[key])
    if schema.get("type") == "array" and isinstance(data, list) and isinstance(schema.get("items"), dict):
        data = [_fill_defaults(schema["items"], item) for item in data]
    return data


def validate_config(config: dict, origin: str = "config") -> dict:
    """Validate and return a copy with defaults filled in; raise :class:`ConfigError` otherwise."""
    schema = yaml.safe_load(SCHEMA.read_text())
    if config is None:
        config = {}
    if not isinstance(config, dict):
        raise ConfigError(f"{origin}: expected a mapping at the top level, got {type(config).__name__}")
    data = copy.deepcopy(config)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        error = errors[0]
        key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
        expectation = error.schema.get("description", "")
        raise ConfigError(f"{origin}: key '{key}': {error.message}" + (f" (expected: {expectation})" if expectation else ""))
    data = _fill_defaults(schema, data)
    _check_semantics(data, origin)
    return data


def _check_semantics(config: dict, origin: str) -> None:
    whiplash = config["whiplash"]
    peak = whiplash.get("peak_time_ms")
    if peak is not None and not peak < whiplash["duration_ms"]:
        raise ConfigError(f"{origin}: key 'whiplash.peak_time_ms': {peak} must be smaller than "
                          f"whiplash.duration_ms = {whiplash['duration_ms']}")
    if whiplash["end_time_ms"] < whiplash["duration_ms"]:
        raise ConfigError(f"{origin}: key 'whiplash.end_time_ms': must be >= whiplash.duration_ms")
    names = [p["name"] for p in config["measured_pulses"]]
    if len(set(names)) != len(names):
        raise ConfigError(f"{origin}: key 'measured_pulses': names must be unique, got {names}")
    for band_name, band in config["tolerances"].items():
        if band["lower"] > band["upper"]:
            raise ConfigError(f"{origin}: key 'tolerances.{band_name}': lower {band['lower']} > upper {band['upper']}")


def load_config(path: Path) -> dict:
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ConfigError(f"{path}: configuration file not found") from None
    except yaml.YAMLError as error:
        raise ConfigError(f"{path}: not valid YAML: {error}") from None
    return validate_config(raw, origin=str(path))


def peak_label(peak_g: float) -> str:
    """Case label of a pulse peak (:func:`spine_model.case_registry.peak_label`, which owns the case names)."""
    from spine_model.case_registry import peak_label as label  # lazy: case_registry imports this module
    return label(peak_g)


def whiplash_cases(config: dict) -> list[str]:
    """The whiplash case names of a validated config (:class:`spine_model.case_registry.CaseRegistry`)."""
    from spine_model.case_registry import CaseRegistry
    return CaseRegistry(config).names("whiplash")
