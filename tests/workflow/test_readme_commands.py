"""Every command the README shows works: its sh blocks (make targets and snakemake calls, as dry
runs in a copy of the repository), its YAML examples and its Python example. The commands are
parsed from README.md, so the test follows the README when it changes."""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from spine_model import REPO

README = REPO / "README.md"
BIN = Path(sys.executable).parent
ENV = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ['PATH']}"}


def _blocks(language: str) -> list[str]:
    return re.findall(rf"^```{language}\n(.*?)^```", README.read_text(encoding="utf-8"), flags=re.M | re.S)


def _commands() -> list[list[str]]:
    """The README's shell commands, each split into words (comments dropped)."""
    return [words for block in _blocks("sh") for line in block.splitlines()
            if (words := shlex.split(line, comments=True))]


COMMANDS = _commands()
SNAKEMAKE = [words for words in COMMANDS if Path(words[0]).name == "snakemake"]
MAKE = [words for words in COMMANDS if words[0] == "make"]
OPTIONS_WITH_VALUES = {"--cores", "-c", "--configfile", "--config", "--jobs", "-j"}


def _targets(words: list[str]) -> list[str]:
    """Positional arguments (targets) of a snakemake command."""
    targets, skip = [], False
    for word in words[1:]:
        if skip:
            skip = False
        elif word.startswith("-"):
            skip = word in OPTIONS_WITH_VALUES
        else:
            targets.append(word)
    return targets


def test_the_readme_shows_the_commands():
    assert len(SNAKEMAKE) >= 6 and {"report", "test"} <= {words[1] for words in MAKE}
    assert all(words[0] == ".venv/bin/snakemake" for words in SNAKEMAKE), "the README runs the venv's snakemake"
    assert any("--config" in words for words in SNAKEMAKE) and any("--configfile" in words for words in SNAKEMAKE)


@pytest.mark.parametrize("words", [w for w in SNAKEMAKE if {"--configfile", "--config"} & set(w)], ids=shlex.join)
def test_targets_come_before_configfile(words):
    """--configfile and --config take several values: a target after their values would be read as
    one more config file (or config entry), so it must come first."""
    for option in ("--configfile", "--config"):
        if option in words:
            after = words[words.index(option) + 1:]
            assert after and not after[0].startswith("-"), f"{option} needs a value: {shlex.join(words)}"
            assert len(after) == 1 or after[1].startswith("-"), (
                f"put the target before {option}: {shlex.join(words)}")


def test_yaml_examples_are_valid_configurations():
    from spine_model.cases.config import validate_config
    from spine_model.model.parameters import resolve_model
    examples = [yaml.safe_load(block) for block in _blocks("yaml")]
    assert examples, "the README shows YAML examples"
    for example in examples:
        config = validate_config(example, origin="README.md yaml example")
        if example.get("model_overrides"):
            resolve_model(config["model_overrides"])  # names known, values in range


# --- the commands themselves ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def repo_copy(tmp_path_factory) -> Path:
    """A copy of the repository without results, with the README's YAML examples as my_config.yaml
    (and the measured pulse file it names, a 105 ms triangle of 8.5 g)."""
    copy = tmp_path_factory.mktemp("readme") / "repo"
    shutil.copytree(REPO, copy, ignore=shutil.ignore_patterns(".venv", "results", "logs", ".snakemake", "_build",
                                                               "_generated", ".git", "__pycache__", ".pytest_cache"))
    merged = {}
    for block in _blocks("yaml"):
        merged.update(yaml.safe_load(block))
    (copy / "my_config.yaml").write_text(yaml.safe_dump(merged))
    for pulse in merged.get("measured_pulses", []):
        path = copy / pulse["file"]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("time_ms,accel_g\n0,0\n52.5,8.5\n105,0\n")
    return copy


@pytest.mark.slow
@pytest.mark.parametrize("words", SNAKEMAKE, ids=shlex.join)
def test_snakemake_command_dry_run(repo_copy, words):
    """The command as written, as a dry run (-n): the configuration is accepted and the jobs planned."""
    command = [sys.executable, "-m", "snakemake", *words[1:], "-n"]
    run = subprocess.run(command, cwd=repo_copy, env=ENV, capture_output=True, text=True, timeout=600)
    output = run.stdout + run.stderr
    assert run.returncode == 0, f"{shlex.join(words)}:\n{output[-3000:]}"
    assert "This was a dry-run" in output or "Nothing to be done" in output, output[-2000:]
    for target in _targets(words):
        if target.endswith(".csv"):  # a single case: the report is not planned
            assert "rule report:" not in run.stdout and "report/_build" not in run.stdout, shlex.join(words)


@pytest.mark.slow
def test_measured_pulse_case_of_the_readme_is_planned(repo_copy):
    """'Name it in the config and the case whiplash_<name>_none appears.'"""
    names = [p["name"] for block in _blocks("yaml") for p in (yaml.safe_load(block).get("measured_pulses") or [])]
    assert names
    target = f"results/cases/whiplash_{names[0]}_none/metrics.csv"
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", target, "--configfile", "my_config.yaml",
                          "-n"], cwd=repo_copy, env=ENV, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    assert target in run.stdout


@pytest.mark.parametrize("words", MAKE, ids=shlex.join)
def test_make_target_exists(words):
    """make -n prints what the target would do without doing it: the target exists and is complete."""
    run = subprocess.run(["make", "-n", *words[1:]], cwd=REPO, env=ENV, capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert "snakemake" in run.stdout or "pytest" in run.stdout, run.stdout


@pytest.mark.slow
def test_python_example_runs(tmp_path):
    """The README's Python example, run as written in an empty folder."""
    blocks = _blocks("python")
    assert blocks, "the README shows a Python example"
    for block in blocks:
        run = subprocess.run([sys.executable, "-c", block], cwd=tmp_path, env={**ENV, "PYTHONPATH": str(REPO)},
                             capture_output=True, text=True, timeout=600)
        assert run.returncode == 0, run.stderr[-3000:]
    assert (tmp_path / "model.yaml").is_file()
