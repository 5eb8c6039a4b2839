"""Where the closed loop's time goes: kernel time by the source function that made each kernel.

``python -m pure_jax.bench.profile [--batch 512] [--seconds 1] [--devices 1] [--top 25] [--program loop] [--by function]``

Runs the reduced closed loop once to compile and once under ``jax.profiler`` (a Perfetto
trace, read back here), then attributes every kernel's time to the innermost Python
function of its HLO instruction's stack frame (XLA keeps JAX's source locations in the
compiled module). Prints the ``--top`` functions by their share of the attributed kernel
time (loops' own events span their bodies' kernels, so they are left out). ``--sweep 1024,2048,4096`` instead prints throughput
against batch size (compile apart, as ``pure-jax bench``).

Shares are of kernel time on the devices; a loaded machine stretches them alike.
"""
from __future__ import annotations

import argparse
import collections
import glob
import gzip
import json
import os
import re
import sys
import tempfile
import time


def _frames(hlo_text: str) -> dict[str, tuple[str, str, int]]:
    """Instruction name -> (file, function, line) of its innermost stack frame."""
    files, funcs, locs, frames = {}, {}, {}, {}
    section = None
    for line in hlo_text.split("\n"):
        if line in ("FileNames", "FunctionNames", "FileLocations", "StackFrames"):
            section = line
            continue
        if section and not line.strip():
            section = None
            continue
        if section == "FileNames":
            i, name = line.split(" ", 1)
            files[int(i)] = os.path.basename(name.strip('"'))
        elif section == "FunctionNames":
            i, name = line.split(" ", 1)
            funcs[int(i)] = name.strip('"')
        elif section == "FileLocations":
            m = re.match(r"(\d+) \{file_name_id=(\d+) function_name_id=(\d+) line=(\d+)", line)
            if m:
                locs[int(m.group(1))] = (files[int(m.group(2))], funcs[int(m.group(3))], int(m.group(4)))
        elif section == "StackFrames":
            m = re.match(r"(\d+) \{file_location_id=(\d+)", line)
            if m:
                frames[int(m.group(1))] = int(m.group(2))
    out = {}
    for line in hlo_text.split("\n"):
        m = re.match(r"\s*(?:ROOT )?%([\w.\-]+) = .*?stack_frame_id=(\d+)", line)
        if m and int(m.group(2)) in frames:
            out[m.group(1)] = locs.get(frames[int(m.group(2))], ("?", "?", 0))
    return out


def _kernel_times(trace_dir: str) -> tuple[collections.Counter, collections.Counter]:
    """Total duration (us) and number of calls per trace event name (kernel names carry their
    HLO instruction name)."""
    path = glob.glob(os.path.join(trace_dir, "**", "*.trace.json.gz"), recursive=True)[0]
    with gzip.open(path) as f:
        events = json.load(f)["traceEvents"]
    times, calls = collections.Counter(), collections.Counter()
    for e in events:
        if e.get("ph") == "X" and "dur" in e:
            name = e["name"].split(":")[0]
            times[name] += e["dur"]
            calls[name] += 1
    return times, calls


def _shapes(hlo_text: str) -> dict[str, str]:
    """Instruction name -> its result shape as the compiled module prints it (a tuple: up to its
    first element)."""
    out = {}
    for line in hlo_text.split("\n"):
        m = re.match(r"\s*(?:ROOT )?%([\w.\-]+) = (\S+)", line)
        if m:
            out[m.group(1)] = m.group(2)
    return out


def profile(batch: int, seconds: float, top: int, program: str = "loop", by: str = "function") -> None:
    import jax
    from pure_jax.bench.run import gradient_programs, loop_program
    if program == "loop":
        from pure_jax import sim
        _, _, fn, inputs = loop_program("reduced", batch, seconds)
        # under a trace the rollout is the one-device program on the whole batch (an outer jit's
        # compile options are the ones that count: the loop's own)
        fn = jax.jit(fn, compiler_options=sim.loop_compiler_options())
    else:   # the smooth objective ("value") or its gradient ("forward", "reverse"), as bench times them
        fns, z = gradient_programs(batch, seconds)
        fn, inputs = fns[program], (z,)
    hlo = fn.lower(*inputs).compile().as_text()
    where = _frames(hlo)
    jax.block_until_ready(fn(*inputs))
    with tempfile.TemporaryDirectory() as d:
        with jax.profiler.trace(d, create_perfetto_trace=True):
            t0 = time.perf_counter()
            jax.block_until_ready(fn(*inputs))
            wall = time.perf_counter() - t0
        times, calls = _kernel_times(d)
    # A while or conditional thunk's event spans the kernels of its body, which have events of
    # their own (checked in a trace): counting it too would count its body twice, so loops
    # are left out of the shares (counted in, as "loop overhead", they made every loop's
    # function look about twice its cost). Thunks may run
    # concurrently, so the total can exceed the wall time.
    is_loop = lambda name: name.startswith(("while", "cond"))
    loops = sum(us for name, us in times.items() if name in where and is_loop(name))
    kernels = collections.Counter({name: us for name, us in times.items() if name in where and not is_loop(name)})
    total = sum(kernels.values())
    print(f"batch {batch}, {seconds} s simulated, {jax.local_device_count()} device(s), {wall * 1e3:.0f} ms wall "
          f"(traced): {total / 1e3:.1f} ms of kernel time attributed (loops, spanning their kernels: "
          f"{loops / 1e3:.1f} ms, not counted)")
    if by == "kernel":   # each kernel apart: its calls, mean time, result shape and source line
        shapes = _shapes(hlo)
        for name, us in kernels.most_common(top):
            f, fun, line = where[name]
            print(f"  {100 * us / total:5.1f} %  {us / 1e3:8.2f} ms  {calls[name]:6d} x {us / calls[name]:7.1f} us  "
                  f"{name}  {shapes.get(name, '?')[:48]}  {f}:{fun}:{line}")
        return
    by_fn = collections.Counter()
    for name, us in kernels.items():
        f, fun, _ = where[name]
        by_fn[f"{f}:{fun}"] += us
    for key, us in by_fn.most_common(top):
        print(f"  {100 * us / total:5.1f} %  {us / 1e3:8.2f} ms  {key}")


def sweep(batches, seconds: float) -> None:
    from pure_jax.bench.run import closed_loop
    for b in batches:
        r = closed_loop("reduced", b, seconds)
        print(f"batch {b}: {r['rider_seconds_per_s']:.0f} rider-s/s (compile {r['compile_s']:.1f} s apart)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.profile", description=__doc__.split("\n\n")[0])
    ap.add_argument("--batch", type=int, default=512)
    ap.add_argument("--seconds", type=float, default=1.0)
    ap.add_argument("--devices", type=int, default=1, help="JAX CPU devices (set before JAX starts)")
    ap.add_argument("--top", type=int, default=25)
    ap.add_argument("--sweep", type=str, default=None, help="comma-separated batch sizes: throughput instead")
    ap.add_argument("--program", choices=("loop", "value", "forward", "reverse"), default="loop",
                    help="the closed loop (default), or the smooth objective or its gradient as bench times them")
    ap.add_argument("--by", choices=("function", "kernel"), default="function",
                    help="shares by source function (default), or kernel by kernel with its calls, mean time "
                         "and result shape (which shows layout copies)")
    a = ap.parse_args(argv)
    if "jax" in sys.modules:
        raise SystemExit("pure_jax.bench.profile must set the device count before JAX is imported")
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "")
                               + f" --xla_force_host_platform_device_count={a.devices}").strip()
    if a.sweep:
        sweep([int(x) for x in a.sweep.split(",")], max(a.seconds, 2.0))
    else:
        profile(a.batch, a.seconds, a.top, a.program, a.by)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
