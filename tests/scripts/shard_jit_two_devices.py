"""pure_jax.shard.jit on two CPU devices, on a toy program (tests/test_scale.py runs it with
XLA_FLAGS=--xla_force_host_platform_device_count=2): each call's result is jax.jit's, on the
device its argument was committed to; inside another jit it traces as jax.jit does.

As one of two jax.distributed processes (COORDINATOR 2 PROCESS_ID), each process runs the toy
program on both its devices and gathers one row per process with pure_jax.shard.gather.

usage: shard_jit_two_devices.py [COORDINATOR NUM_PROCESSES PROCESS_ID]  (prints one JSON line)
"""
import json
import sys

from pure_jax import shard

if len(sys.argv) > 1:
    shard.initialize(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402


def scaled_sum(scale, x, offset):   # scale static, offset a Python number
    return jnp.sum(x * scale, axis=-1) + offset


toy = shard.jit(scaled_sum, static_argnums=(0,), compiler_options=lambda: {})
d0, d1 = jax.local_devices()
x = np.arange(12.0, dtype=np.float32).reshape(3, 4)
want = np.asarray(jax.jit(scaled_sum, static_argnums=(0,))(3.0, x, 0.5))
outs = [toy(3.0, jax.device_put(x, d), 0.5) for d in (d0, d1, d0)]
nested = jax.jit(lambda y: toy(3.0, y, 0.5) * 2.0)(x)
report = {"devices": [sorted(d.id for d in y.devices()) for y in outs],
          "equal": [bool(np.array_equal(np.asarray(y), want)) for y in outs],
          "nested_equal": bool(np.array_equal(np.asarray(nested), want * 2.0))}
if jax.process_count() > 1:
    rows = shard.gather(np.full((1, 3), float(jax.process_index()), np.float32) + np.asarray(outs[1])[None])
    report["gathered"] = np.asarray(rows).tolist()
print(json.dumps(report))
