"""Send a Snakemake job's stdout / stderr to its log file; loud warnings also to the console."""
from __future__ import annotations

import contextlib
import sys
import traceback
import warnings
from pathlib import Path


class LoudWarning(UserWarning):
    """A warning the user must see (an implausible input or a non-physical result): inside
    :func:`redirect_to_log` it goes to the job's log and to the console Snakemake shows."""


@contextlib.contextmanager
def redirect_to_log(path):
    """Everything printed inside goes to ``path``; an exception is logged, then re-raised; a
    :class:`LoudWarning` is written to the log and to the console."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    console = sys.stderr
    with open(path, "w") as stream, contextlib.redirect_stdout(stream), contextlib.redirect_stderr(stream), \
            warnings.catch_warnings():
        def show_loudly(message, category, filename, lineno, file=None, line=None):
            stream.write(warnings.formatwarning(message, category, filename, lineno, line))
            if issubclass(category, LoudWarning):
                console.write(f"WARNING ({Path(path).name}): {message}\n")
                console.flush()

        warnings.showwarning = show_loudly
        try:
            yield
        except BaseException:
            traceback.print_exc(file=stream)
            stream.flush()
            raise
