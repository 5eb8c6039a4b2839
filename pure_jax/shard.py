"""Scale-out: the trial batch axis over every local device, and over hosts.

Within one process, :func:`shard_batch` lays the leading (trial) axis of every
input over all local devices with a 1-D mesh; the vmapped rollout is
embarrassingly parallel, so jit partitions it with no communication and each
trial computes exactly what it would on one device. On CPUs, several devices
come from ``XLA_FLAGS=--xla_force_host_platform_device_count=N`` (set before
JAX is imported); on a GPU machine they are its GPUs.

Across processes (a cluster, or two processes on loopback), :func:`initialize`
starts ``jax.distributed``; each process runs its own slice of the trial table
(:func:`process_slice`) and :func:`gather` concatenates every slice on every
process, so all processes end with the same, complete result; :func:`sum_over_processes`
adds up partial sums (the tuner's objective over each process's trials).
"""
from __future__ import annotations

import jax
import numpy as np


def initialize(coordinator: str, num_processes: int, process_id: int) -> None:
    """``jax.distributed.initialize`` with CPU collectives that work across processes (gloo)."""
    # Only CPU collectives read this; asking for the backend here would start it too early.
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    jax.distributed.initialize(coordinator_address=coordinator, num_processes=num_processes, process_id=process_id)


def n_local() -> int:
    return jax.local_device_count()


P = jax.sharding.PartitionSpec


def batch_mesh():
    """A 1-D mesh ``("batch",)`` over all local devices (None with one device)."""
    devices = jax.local_devices()
    if len(devices) < 2:
        return None
    return jax.sharding.Mesh(np.asarray(devices), ("batch",))


def batch_sharding():
    """Sharding of a leading batch axis over all local devices (None with one device)."""
    mesh = batch_mesh()
    return None if mesh is None else jax.sharding.NamedSharding(mesh, P("batch"))


def shard_batch(tree, sharding=None):
    """Places every array leaf with a leading axis on ``sharding`` (default: all local devices)."""
    sharding = sharding if sharding is not None else batch_sharding()
    if sharding is None:
        return tree
    return jax.tree_util.tree_map(lambda x: x if getattr(x, "ndim", 0) == 0 else jax.device_put(x, sharding), tree)


def process_slice(n: int) -> slice:
    """This process's contiguous share of ``n`` items."""
    p, k = jax.process_index(), jax.process_count()
    per = -(-n // k)
    return slice(min(p * per, n), min((p + 1) * per, n))


def gather(tree):
    """Concatenates each process's leading-axis slice, in process order, on every process."""
    if jax.process_count() == 1:
        return tree
    from jax.experimental import multihost_utils
    sizes = multihost_utils.process_allgather(np.asarray([jax.tree_util.tree_leaves(tree)[0].shape[0]]))
    sizes = np.asarray(sizes).ravel()
    width = int(sizes.max())
    def pad_gather(x):
        x = np.asarray(x)
        padded = np.zeros((width,) + x.shape[1:], x.dtype)
        padded[: x.shape[0]] = x
        g = np.asarray(multihost_utils.process_allgather(padded))  # (processes, width, ...)
        return np.concatenate([g[i, : sizes[i]] for i in range(len(sizes))])
    return jax.tree_util.tree_map(pad_gather, tree)


def sum_over_processes(x: np.ndarray) -> np.ndarray:
    """``x`` (1-D) summed over the ``jax.distributed`` processes, in process order (``x`` itself
    alone): the partial sums of a mean whose terms the processes hold between them."""
    if jax.process_count() == 1:
        return x
    from jax.experimental import multihost_utils
    # float32 on the wire (JAX's default dtype; the parts are float32 sums), added in float64
    return np.sum(np.asarray(multihost_utils.process_allgather(np.asarray(x, np.float32)), np.float64), axis=0)
