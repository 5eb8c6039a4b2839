"""Keeps library start-up noise away from the user.

``import mujoco.mjx`` prints "Failed to import warp" to stdout; the CLI's stdout
is for results, so MJX is imported through :func:`import_mjx`.
"""
from __future__ import annotations

import contextlib
import io


def import_mjx():
    """Imports and returns ``mujoco.mjx`` with its import-time prints swallowed."""
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        from mujoco import mjx  # noqa: PLC0415
    return mjx
