"""Pipeline configuration: YAML validated against ``workflow/schemas/config.schema.yaml``.

Errors name the file, the key path and what was expected; defaults from the schema are filled in.
"""
from __future__ import annotations
from spine_model import REPO

import copy
import math
from pathlib import Path

import jsonschema
import yaml

SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"


class ConfigError(ValueError):
    """The configuration is invalid; the message names file, key and expectation."""


DEFAULT_CONFIGFILE = "config/config.yaml"
COMMAND_LINE = "--config"


def _is_finite_number(checker, instance) -> bool:
    # JSON Schema's 'number' admits NaN and infinity (YAML .nan / .inf), which pass every bound
    # (NaN compares false) and crash deep inside a run: here every number must be finite
    return (jsonschema.Draft202012Validator.TYPE_CHECKER.is_type(instance, "number")
            and math.isfinite(instance))


FiniteValidator = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine("number", _is_finite_number))


def load_schema() -> dict:
    return yaml.safe_load(SCHEMA.read_text())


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


def _schema_types(schema: dict) -> list[str]:
    types = schema.get("type", [])
    return [types] if isinstance(types, str) else list(types)


def _coerce_scalar(text: str, types: list[str]):
    """A command-line string read as the scalar type the schema expects; unchanged when it is none
    of them (the validation then names the key and the expected type)."""
    stripped = text.strip()
    if "null" in types and stripped in ("", "null", "Null", "NULL", "~"):
        return None
    if "boolean" in types and stripped.lower() in ("true", "false"):
        return stripped.lower() == "true"
    if "integer" in types:
        try:
            return int(stripped)
        except ValueError:
            pass
    if "number" in types:
        try:
            return float(stripped)  # non-finite values ('nan', 'inf') are then rejected by the schema
        except ValueError:
            pass
    return text


def coerce_to_schema(data, schema: dict):
    """``data`` with its strings converted to the numbers, booleans and nulls the schema expects.

    Snakemake parses ``--config key=value`` with YAML's BaseLoader, which keeps every nested scalar as
    text: ``--config 'model_overrides={"ligament.damping_time": 0.01}'`` arrives as the string '0.01'.
    Applied to the command-line values only: in a YAML file a quoted number stays an error.
    """
    if isinstance(data, str):
        return _coerce_scalar(data, _schema_types(schema))
    if isinstance(data, dict):
        properties = schema.get("properties", {})
        extra = schema.get("additionalProperties")
        return {key: coerce_to_schema(value, properties[key] if key in properties
                                      else extra if isinstance(extra, dict) else {})
                for key, value in data.items()}
    if isinstance(data, list):
        items = schema.get("items")
        return [coerce_to_schema(value, items if isinstance(items, dict) else {}) for value in data]
    return data


def _merge(base: dict, update: dict) -> dict:
    """``update`` merged into a copy of ``base``, mappings key by key (as Snakemake merges configs)."""
    merged = copy.deepcopy(base)
    for key, value in update.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def _has_path(data, path: tuple) -> bool:
    for key in path:
        if isinstance(data, dict) and key in data:
            data = data[key]
        elif isinstance(data, list) and isinstance(key, int) and 0 <= key < len(data):
            data = data[key]
        else:
            return False
    return True


def _origin_of(origin, path: tuple) -> str:
    return origin(path) if callable(origin) else origin


def _error_path(error: jsonschema.ValidationError) -> tuple:
    """The key path of an error; for an unknown key, the path of that key (to find its source)."""
    path = tuple(error.absolute_path)
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        known = error.schema.get("properties", {})
        unknown = [key for key in error.instance if key not in known]
        if unknown:
            return path + (unknown[0],)
    return path


def _error_text(error: jsonschema.ValidationError) -> str:
    if isinstance(error.instance, float) and not math.isfinite(error.instance) and error.validator == "type":
        return f"{error.instance!r} is not a finite number"
    return error.message


def validate_config(config: dict, origin="config", command_line: dict | None = None) -> dict:
    """Validate and return a copy with defaults filled in; raise :class:`ConfigError` otherwise.

    ``origin`` names the source in messages: a text, or a function of the key path (a tuple)
    returning the file or option the key came from. ``command_line``: values given as text on the
    command line (Snakemake ``--config``), read by the schema's types and merged over ``config``.
    """
    schema = load_schema()
    if config is None:
        config = {}
    if not isinstance(config, dict):
        raise ConfigError(f"{_origin_of(origin, ())}: expected a mapping at the top level, got {type(config).__name__}")
    data = copy.deepcopy(config)
    if command_line:
        data = _merge(data, coerce_to_schema(dict(command_line), schema))
    validator = FiniteValidator(schema)
    # the first key in order; at one key the type error first (NaN / inf also break the bounds)
    errors = sorted(validator.iter_errors(data), key=lambda e: ([str(p) for p in e.absolute_path],
                                                               e.validator != "type"))
    if errors:
        error = errors[0]
        key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
        expectation = error.schema.get("description", "")
        raise ConfigError(f"{_origin_of(origin, _error_path(error))}: key '{key}': {_error_text(error)}"
                          + (f" (expected: {expectation})" if expectation else ""))
    data = _fill_defaults(schema, data)
    _check_semantics(data, origin)
    return data


def _check_semantics(config: dict, origin) -> None:
    whiplash = config["whiplash"]
    peak = whiplash.get("peak_time_ms")
    if peak is not None and not peak < whiplash["duration_ms"]:
        raise ConfigError(f"{_origin_of(origin, ('whiplash', 'peak_time_ms'))}: key 'whiplash.peak_time_ms': {peak} "
                          f"must be smaller than whiplash.duration_ms = {whiplash['duration_ms']}")
    if whiplash["end_time_ms"] < whiplash["duration_ms"]:
        raise ConfigError(f"{_origin_of(origin, ('whiplash', 'end_time_ms'))}: key 'whiplash.end_time_ms': "
                          "must be >= whiplash.duration_ms")
    names = [p["name"] for p in config["measured_pulses"]]
    if len(set(names)) != len(names):
        raise ConfigError(f"{_origin_of(origin, ('measured_pulses',))}: key 'measured_pulses': names must be unique, "
                          f"got {names}")
    for band_name, band in config["tolerances"].items():
        if band["lower"] > band["upper"]:
            raise ConfigError(f"{_origin_of(origin, ('tolerances', band_name))}: key 'tolerances.{band_name}': "
                              f"lower {band['lower']} > upper {band['upper']}")


def load_config(path: Path) -> dict:
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ConfigError(f"{path}: configuration file not found") from None
    except yaml.YAMLError as error:
        raise ConfigError(f"{path}: not valid YAML: {error}") from None
    return validate_config(raw, origin=str(path))


def _display_path(path, root: Path) -> str:
    path = Path(path)
    try:
        return str(path.resolve().relative_to(root.resolve()))
    except ValueError:
        return str(path)


def validate_workflow_config(config: dict, configfiles=(), command_line: dict | None = None,
                             root: Path | None = None, default: str = DEFAULT_CONFIGFILE) -> dict:
    """Validate the configuration Snakemake merged from ``default`` (the Snakefile's configfile),
    the ``--configfile`` files and the ``--config`` values; a message names the source of the bad
    key: '--config', the last of the files that sets it, or all of them.

    For the Snakefile: ``validate_workflow_config(config, workflow.config_settings.configfiles,
    workflow.config_settings.config)``.
    """
    root = Path.cwd() if root is None else Path(root)
    files = [default] + [_display_path(f, root) for f in configfiles or ()]
    loaded = []
    for name in files:
        try:
            loaded.append((name, yaml.safe_load((root / name).read_text()) or {}))
        except (OSError, yaml.YAMLError):  # Snakemake has read them already; only for the messages
            loaded.append((name, {}))
    command_line = dict(command_line or {})

    def origin(path: tuple) -> str:
        if path and _has_path(command_line, path):
            return COMMAND_LINE
        for name, data in reversed(loaded):
            if path and _has_path(data, path):
                return name
        sources = list(dict.fromkeys(files)) + ([COMMAND_LINE] if command_line else [])
        return "config (" + (", ".join(sources[:-1]) + " and " + sources[-1] if len(sources) > 1 else sources[0]) + ")"

    return validate_config(config, origin=origin, command_line=command_line)
