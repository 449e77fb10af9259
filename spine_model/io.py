"""Atomic file output: a result file either appears complete or not at all.

Results are written with the permissions of ordinary files and folders under the user's umask
(0644 / 0755 with the usual umask 022): ``tempfile`` creates its files 0600 and folders 0700, which
would otherwise carry over to the published result.
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pandas as pd


def _umask() -> int:
    mask = os.umask(0o022)  # reading the umask means setting it: set it straight back
    os.umask(mask)
    return mask


def file_mode() -> int:
    """Permissions of a new ordinary file under the current umask (0644 for umask 022)."""
    return 0o666 & ~_umask()


def directory_mode() -> int:
    """Permissions of a new ordinary folder under the current umask (0755 for umask 022)."""
    return 0o777 & ~_umask()


def temporary_directory(parent: Path, name: str) -> Path:
    """A new hidden folder ``parent/.<name>.*`` to fill and then rename into place, with the
    permissions of an ordinary folder (tempfile.mkdtemp makes it 0700)."""
    path = Path(tempfile.mkdtemp(dir=parent, prefix=f".{name}."))
    os.chmod(path, directory_mode())
    return path


def atomic_write_text(path: Path, text: str) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w") as stream:
            stream.write(text)
        os.chmod(temporary, file_mode())  # mkstemp makes it 0600
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def atomic_write_csv(path: Path, frame: pd.DataFrame, float_format: str | None = "%.6g") -> None:
    atomic_write_text(path, frame.to_csv(index=False, float_format=float_format, lineterminator="\n"))
