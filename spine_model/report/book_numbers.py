"""Sphinx extension of the report: the numbers quoted in the prose, as MyST substitutions.

The pages write ``{{key}}`` where they quote a result. The texts are generated from the results of
the run by ``workflow/scripts/render_report_inputs.py`` (``spine_model.report.numbers``) into
``_generated/numbers.yml``; this extension loads that file into ``myst_substitutions`` when the
configuration is read. Without the file the build stops (run the workflow first), and a key a page
uses that the file lacks is a MyST warning, an error in the report build (``-W``).
"""
from pathlib import Path

import yaml
from sphinx.errors import ConfigError

NUMBERS_FILE = Path("_generated") / "numbers.yml"


def load_numbers(app, config) -> None:
    path = Path(app.srcdir) / NUMBERS_FILE
    if not path.is_file():
        raise ConfigError(f"{path}: missing; it is written by workflow/scripts/render_report_inputs.py "
                          "(snakemake report_inputs) from the results of the run")
    try:
        numbers = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: invalid YAML ({exc})") from exc
    if not isinstance(numbers, dict) or not all(isinstance(v, str) for v in numbers.values()):
        raise ConfigError(f"{path}: expected a mapping of substitution names to texts")
    config.myst_substitutions = {**(config.myst_substitutions or {}), **numbers}


def setup(app):
    app.connect("config-inited", load_numbers)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
