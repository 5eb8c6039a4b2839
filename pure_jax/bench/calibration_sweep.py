"""What single constants do to the study's cells: the calibration fit's simulator at changed constants.

``python -m pure_jax.bench.calibration_sweep [--populations P] [--calibration FILE] NAME=V[,NAME=V] ...``:
the active calibration and each change (one or more constants set to a value) on the fit's own
populations (``optimise.calibrate.Simulator``: the study's protocol, one trial per rider, course
and mode, common random numbers), one row each of per-mode Tc, Ct, Cm, Ci, the narrow S-turn's
Tc and Ci and shared control's completion; means over the populations. A diagnosis of the
calibration (docs/calibration.md), not a benchmark.
"""
from __future__ import annotations

import argparse

import numpy as np

COLUMNS = (("Tc", "no_sc"), ("Tc", "sc"), ("Ct", "no_sc"), ("Cm", "no_sc"), ("Ci", "no_sc"), ("Ct", "sc"),
           ("Cm", "sc"), ("Ci", "sc"), ("Tc", "STN"), ("Ci", "STN"), ("completed", "sc"))


def parse_change(text: str) -> dict[str, float]:
    from pure_jax.errors import InputError
    from pure_jax.rider import calibration
    out = {}
    for part in text.split(","):
        name, sep, value = part.partition("=")
        if not sep or name not in calibration.CONSTANTS:
            raise InputError("change", part, f"expected NAME=VALUE with NAME one of {', '.join(calibration.NAMES)}")
        out[name] = float(value)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("changes", nargs="*", metavar="NAME=V[,NAME=V]")
    ap.add_argument("--populations", type=int, default=2)
    from pure_jax.cli import add_calibration_args
    add_calibration_args(ap)
    a = ap.parse_args()
    from optimise import calibrate
    from pure_jax import params as P
    from pure_jax.rider import calibration
    calibration.use(a.calibration)
    start = calibration.active().values
    names = calibration.NAMES
    base = np.asarray(calibration.as_vector(start, names), np.float64)
    rows = [("calibration", base)]
    for text in a.changes:
        theta = base.copy()
        for name, v in parse_change(text).items():
            theta[names.index(name)] = v
        rows.append((text, theta))
    cfg = calibrate.CalibrateConfig(names=names, populations=a.populations)
    cells = calibrate.Simulator(cfg, start, P.defaults(), progress=False).cells(np.array([t for _, t in rows]))
    width = max(len(label) for label, _ in rows)
    print("change".ljust(width), " ".join(f"{k + ' ' + c:>12s}" for k, c in COLUMNS))
    for (label, _), c in zip(rows, cells):
        print(label.ljust(width), " ".join(f"{np.nanmean(c[key]):12.2f}" for key in COLUMNS))


if __name__ == "__main__":
    main()
