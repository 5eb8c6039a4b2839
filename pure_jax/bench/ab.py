"""Two source trees timed in turns: the same programs, compiled once in each, one call of each per round.

``python -m pure_jax.bench.ab BASE_TREE NEW_TREE [--rounds 10] [--batch 128] [--seconds 2] [--loop-batch 512] [--devices 1]``

Each tree (a checkout: ``git worktree add /tmp/base HEAD~1``) runs in a long-lived worker
process of its own with one JAX CPU device: it compiles the smooth objective and its
forward-mode gradient as ``pure-jax bench`` times them (``pure_jax.bench.run.gradient_programs``) and,
with ``--loop-batch``, the closed loop (``pure_jax.bench.run.loop_program``, 1 s), then times one call
per request. With ``--devices 2`` each worker splits the CPU into that many JAX devices and
the loop shards its batch over them, as ``pure-jax bench`` runs it (on one device held to one
core, removed work hardly shows: docs/throughput_log.md); the smooth programs
stay on one device. The coordinator asks each worker for one call of each program per round, in
turns, so a slow spell of a shared machine costs both trees alike, and prints each one's best
and median, and the gradient ratio. It also prints both trees' objective and gradient, and a digest of
the loop's results, to show whether a change moved them.
"""
from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import subprocess
import sys
import time


def worker(tree: str, batch: int, seconds: float, loop_batch: int, devices: int = 1) -> None:
    # this file's own tree started the worker: the tree under test comes first, its package too
    sys.path.insert(0, tree)
    for name in [m for m in sys.modules if m.split(".")[0] in ("pure_jax", "bench")]:
        del sys.modules[name]
    os.chdir(tree)
    import jax
    import numpy as np
    try:
        from pure_jax.bench.run import gradient_programs, loop_program
    except ModuleNotFoundError:   # a tree from before the benchmarks moved into the package
        from bench.run import gradient_programs, loop_program
    fns, z = gradient_programs(batch, seconds)
    progs = {k: (fns[k], (z,)) for k in ("value", "forward")}
    if loop_batch:
        from pure_jax import sim
        _, _, fn, inputs = loop_program("reduced", loop_batch, 1.0)
        options = getattr(sim, "loop_compiler_options", lambda: None)()   # a base tree may predate them
        # over several devices: the batched rollout itself, which shards outside a trace
        progs["loop"] = (fn if devices > 1 else jax.jit(fn, compiler_options=options), inputs)
    out = {k: jax.block_until_ready(f(*a)) for k, (f, a) in progs.items()}
    import pure_jax
    assert os.path.dirname(os.path.dirname(os.path.abspath(pure_jax.__file__))) == os.path.abspath(tree), pure_jax.__file__
    digest = ""
    if loop_batch:
        h = hashlib.sha1()
        for x in jax.tree_util.tree_leaves(out["loop"]):
            h.update(np.ascontiguousarray(np.asarray(x)).tobytes())
        digest = " loop results " + h.hexdigest()[:12]
    print("READY", float(np.asarray(out["value"])), np.asarray(out["forward"]).tolist(), digest, flush=True)
    for line in sys.stdin:
        f, a = progs[line.strip()]
        t0 = time.perf_counter()
        jax.block_until_ready(f(*a))
        print(f"{(time.perf_counter() - t0) * 1e3:.2f}", flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.ab", description=__doc__.split("\n\n")[0])
    ap.add_argument("base")
    ap.add_argument("new")
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--batch", type=int, default=128)
    ap.add_argument("--seconds", type=float, default=2.0)
    ap.add_argument("--loop-batch", type=int, default=0, help="also time the closed loop at this batch (1 s)")
    ap.add_argument("--devices", type=int, default=1, help="JAX CPU devices of each worker (the loop shards over them)")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.worker:
        worker(a.base, a.batch, a.seconds, a.loop_batch, a.devices)
        return 0
    env = dict(os.environ, XLA_FLAGS=f"--xla_force_host_platform_device_count={a.devices}")
    trees = {"base": os.path.abspath(a.base), "new": os.path.abspath(a.new)}
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    workers = {}
    for name, tree in trees.items():
        cmd = [sys.executable, "-m", "pure_jax.bench.ab", tree, tree, "--worker", "--batch", str(a.batch),
               "--seconds", str(a.seconds), "--loop-batch", str(a.loop_batch), "--devices", str(a.devices)]
        workers[name] = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1,
                                         env=env, cwd=here)
    for name, w in workers.items():
        for line in w.stdout:
            if line.startswith("READY"):
                print(name, trees[name], "objective and gradient:", line[6:].strip())
                break
        else:
            raise SystemExit(f"the {name} worker ({trees[name]}) failed to start")
    progs = ["value", "forward"] + (["loop"] if a.loop_batch else [])
    ms = {(n, p): [] for n in workers for p in progs}
    for _ in range(a.rounds):
        for p in progs:
            for n, w in workers.items():
                w.stdin.write(p + "\n")
                ms[(n, p)].append(float(w.stdout.readline()))
    for p in progs:
        print(f"{p:8s}", "  ".join(f"{n}: best {min(ms[(n, p)]):.1f} ms, median {statistics.median(ms[(n, p)]):.1f}"
                                   for n in workers))
    for n in workers:
        print(f"{n}: forward gradient / value, best over best {min(ms[(n, 'forward')]) / min(ms[(n, 'value')]):.2f}x, "
              f"median over median {statistics.median(ms[(n, 'forward')]) / statistics.median(ms[(n, 'value')]):.2f}x")
    for w in workers.values():
        w.stdin.close()
        w.wait()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
