"""Atomic file output: a result file either appears complete or not at all.

Results are written with the permissions of ordinary files and folders under the user's umask
(0644 / 0755 with the usual umask 022): ``tempfile`` creates its files 0600 and folders 0700, which
would otherwise carry over to the published result.
"""
from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import BinaryIO, Callable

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


def atomic_write(path: Path, write: Callable[[BinaryIO], None]) -> Path:
    """The one atomic writer: ``write(stream)`` fills a temporary file (binary) in the target folder,
    which is then given ordinary permissions and moved into place, so a reader never sees a
    half-written file; on any error the temporary file is removed and the target left as it was."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "wb") as stream:
            write(stream)
        os.chmod(temporary, file_mode())  # mkstemp makes it 0600
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise
    return path


def atomic_write_text(path: Path, text: str) -> Path:
    """``text`` as UTF-8, atomically (:func:`atomic_write`)."""
    return atomic_write(path, lambda stream: stream.write(text.encode("utf-8")))


def atomic_copy(source: Path, path: Path) -> Path:
    """A copy of ``source`` at ``path``, atomically (:func:`atomic_write`)."""
    def copy(stream):
        with open(source, "rb") as original:
            shutil.copyfileobj(original, stream)
    return atomic_write(path, copy)


def atomic_write_csv(path: Path, frame: pd.DataFrame, float_format: str | None = "%.6g") -> Path:
    return atomic_write_text(path, frame.to_csv(index=False, float_format=float_format, lineterminator="\n"))
