"""pure_jax.shard.jit on two CPU devices, on a toy program (tests/test_scale.py runs it with
XLA_FLAGS=--xla_force_host_platform_device_count=2): one compile, loaded onto the other
device, the results jax.jit's; and, with the loading broken, a warning and a compile per device.

As one of two jax.distributed processes (COORDINATOR 2 PROCESS_ID), each process runs the toy
program on both its devices: one process compiles it, the other receives it, and each loads it
onto its second device.

usage: shard_jit_two_devices.py [COORDINATOR NUM_PROCESSES PROCESS_ID]  (prints one JSON line)
"""
import json
import sys
import warnings

from pure_jax import shard

if len(sys.argv) > 1:
    shard.initialize(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402


def scaled_sum(scale, x, offset):   # scale static, offset a Python number
    return jnp.sum(x * scale, axis=-1) + offset


toy = shard.jit(scaled_sum, static_argnums=(0,))
d0, d1 = jax.local_devices()
x = np.arange(12.0, dtype=np.float32).reshape(3, 4)
want = np.asarray(jax.jit(scaled_sum, static_argnums=(0,))(3.0, x, 0.5))
outs = [toy(3.0, jax.device_put(x, d), 0.5) for d in (d0, d1, d0)]
report = {"devices": [sorted(d.id for d in y.devices()) for y in outs],
          "equal": [bool(np.array_equal(np.asarray(y), want)) for y in outs],
          "counts": dict(shard.COMPILE_COUNTS)}
if jax.process_count() > 1:
    print(json.dumps(report))
    sys.exit(0)
# a new static value is a new program; with loading broken, the second device compiles its own
shard.COMPILE_COUNTS.clear()
shard._unpickle_onto = lambda blob, device: (_ for _ in ()).throw(RuntimeError("broken on purpose"))
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    outs = [toy(2.0, jax.device_put(x, d), 0.5) for d in (d0, d1)]
want = np.asarray(jax.jit(scaled_sum, static_argnums=(0,))(2.0, x, 0.5))
report.update(broken_equal=[bool(np.array_equal(np.asarray(y), want)) for y in outs],
              broken_counts=dict(shard.COMPILE_COUNTS), warnings=[str(w.message) for w in caught])
print(json.dumps(report))
