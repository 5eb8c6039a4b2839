"""The default tuning job's wall time and peak memory, as a user runs it (targets.md: within
10 minutes, compilation included, and under 4 GB).

``python -m pure_jax.bench.tune_job [--group all] [--json OUT.json]`` runs ``pure-jax tune --group G
--out TMPDIR`` with its defaults in a child process (the device count the command line gives
it: one JAX CPU device per core unless ``XLA_FLAGS`` already sets one) and reports its wall
time, its peak resident memory (:func:`run_measured`) and the values it exported.
``pure-jax bench`` runs it as its last step (``--skip-tune-job`` leaves it out).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

#: targets.md: the default tuning job's limits
WALL_LIMIT_S = 600.0
MEMORY_LIMIT_BYTES = 4e9


def _high_water_rss(pid: int) -> int | None:
    """The process's peak resident memory so far (``VmHWM``, bytes), or None once it is gone."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return None


def run_measured(cmd: list[str], poll_s: float = 0.05, **popen_kwargs) -> dict:
    """Run ``cmd`` to its end: ``{"returncode", "wall_s", "peak_rss_bytes"}``.

    The peak is the child's own high-water mark of resident memory (``VmHWM`` in
    ``/proc/PID/status``, Linux), read every ``poll_s`` while it runs: a high-water mark,
    so only growth in the child's last ``poll_s`` before it exits can be missed. Not the
    kernel's ``ru_maxrss``: that keeps the high-water mark of the memory the child had before
    it exec'd, which is its parent's (a bench process of several GB)."""
    t0 = time.perf_counter()
    child = subprocess.Popen(cmd, **popen_kwargs)
    peak = None
    while child.poll() is None:
        hwm = _high_water_rss(child.pid)
        if hwm is not None:
            peak = hwm if peak is None else max(peak, hwm)
        time.sleep(poll_s)
    return {"returncode": child.returncode, "wall_s": time.perf_counter() - t0, "peak_rss_bytes": peak}


def tune_job(group: str = "all") -> dict:
    """``pure-jax tune --group G`` with its defaults, measured; the child's output goes to
    this process's stderr (its progress bars), so a bench's stdout stays its JSON."""
    from pure_jax import params as P
    with tempfile.TemporaryDirectory(prefix="pure_jax_tune_job_") as out:
        cmd = [sys.executable, "-m", "pure_jax.cli", "tune", "--group", group, "--out", out]
        r = run_measured(cmd, stdout=sys.stderr, stderr=sys.stderr)
        exported = os.path.join(out, f"{group}.yaml")
        values = P.load_params(exported) if r["returncode"] == 0 and os.path.exists(exported) else None
        prov_path = os.path.join(out, f"{group}.json")
        prov = None
        if values is not None and os.path.exists(prov_path):
            with open(prov_path) as f:
                prov = json.load(f)
    peak = r["peak_rss_bytes"]
    tuned = None if values is None else {k: values[k] for k in P.DEFAULT_TUNED}
    return {"command": f"pure-jax tune --group {group} --out DIR", **r,
            "peak_rss_gb": None if peak is None else peak / 1e9,
            "within_wall_limit": r["returncode"] == 0 and r["wall_s"] <= WALL_LIMIT_S,
            "within_memory_limit": None if peak is None else peak < MEMORY_LIMIT_BYTES,
            "exported": tuned, **({} if prov is None else job_figures(prov))}


def job_figures(prov: dict) -> dict:
    """What the job put behind its figures, and its test-set claim (from its provenance)."""
    pooled = prov["test"]["blocks"]["pooled"]["vs_defaults"]["tuned"]
    return {"method": prov["method"], "trials_per_objective_value": prov["sets"]["train"]["trials_per_step"],
            "validation_trials_per_candidate": prov["validation"]["trials_per_candidate"],
            "test_trials_per_set": prov["test"]["trials_per_set"],
            "test_Ci_change": pooled["Ci"]["change"], "test_Ci_relative": pooled["Ci"]["relative"],
            "test_Tc_relative": pooled["Tc"]["relative"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.tune_job", description=__doc__.split("\n\n")[0])
    ap.add_argument("--group", choices=("abu", "mwcu", "all"), default="all")
    ap.add_argument("--json", default=None, help="also write the report here")
    a = ap.parse_args(argv)
    report = tune_job(a.group)
    if a.json:
        from pure_jax.fileio import write_json
        write_json(a.json, report)
    print(json.dumps(report, indent=2))
    return 0 if report["returncode"] == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
