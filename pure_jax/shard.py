"""Scale-out: the trial batch axis over every local device, and over hosts.

Within one process, :func:`over_devices` gives each local device a contiguous share of the
trials and runs on it the very program one device would run on its share (dispatched to
all before any is awaited, so the devices run together). The
rollout is embarrassingly parallel, and a trial's figures do not depend on which other
trials share its batch (tests/test_scale.py), so results are bit-identical to one device.
(Nor, with the exact controller, on its size: ``python -m pure_jax.bench.batch_dependence``; the
smooth controller's strip sums round otherwise in their last bit between 96 and 512 trials.
``optimise.trials.run_trials`` gives each device the same shape whatever the device count.)
(A ``shard_map`` over a mesh was not: XLA compiles the per-device program of a partitioned
module differently, which moved a continuous figure in its last bits.) On CPUs, several
devices come from ``XLA_FLAGS=--xla_force_host_platform_device_count=N`` (set before JAX is
imported); on a GPU machine they are its GPUs.

Across processes (a cluster, or two processes on loopback), :func:`initialize`
starts ``jax.distributed``; each process runs its own slice of the trial table
(:func:`process_slice`) and :func:`gather` concatenates every slice on every
process, so all processes end with the same, complete result, which each then reduces
in trial order.
"""
from __future__ import annotations

import functools

import jax
import jax.numpy as jnp
import numpy as np


def initialize(coordinator: str, num_processes: int, process_id: int) -> None:
    """``jax.distributed.initialize`` with CPU collectives that work across processes (gloo),
    and one collective at once, while every process has just met at the coordinator.

    Why the collective: the first cross-process collective sets up gloo's context, and gloo
    waits only 30 s there for the other processes. A process with fewer trials would reach
    the first :func:`gather` sooner than the others, and on a slow machine wait longer than
    that ("Gloo context initialization failed: DEADLINE_EXCEEDED")."""
    # Only CPU collectives read this; asking for the backend here would start it too early.
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    jax.distributed.initialize(coordinator_address=coordinator, num_processes=num_processes, process_id=process_id)
    from jax.experimental import multihost_utils
    multihost_utils.sync_global_devices("pure_jax.shard.initialize")


def n_local() -> int:
    return jax.local_device_count()


def _shares(n: int, k: int) -> list[slice]:
    """``k`` contiguous shares of ``n`` items, the first ones a ceil(n / k) each."""
    per = -(-n // k) if k else 0
    return [slice(min(i * per, n), min((i + 1) * per, n)) for i in range(k)]


def device_shares(n: int) -> list[slice]:
    """Each local device's contiguous share of ``n`` trials (empty shares dropped)."""
    return [s for s in _shares(n, n_local()) if s.stop > s.start]


def over_devices(fn, shared, batched):
    """``[fn(*shared, *batched_i) for each local device i]``, where ``batched_i`` is ``batched``
    with every array of one or more axes cut to device i's share (:func:`device_shares`) of
    its leading (trial) axis; ``shared``, and the 0-d arrays and numbers of ``batched``, go
    whole to every device. Every call is dispatched before any result is awaited, so the
    devices run at once; the outputs stay on their devices, in device order. Under a trace,
    or with one device and other than one trial, this is ``[fn(*shared, *batched)]``.

    A trial run alone rounds otherwise in the last bits than in a batch of two or more (its
    figures and its forward-mode tangents: 1e-7 relative seen in one physics step, 1.8e-6 in
    the tuner's gradient with a process of one trial; presumably XLA compiles the size-1 axis
    away), while batches of two and more agree: bit for bit for the closed loop's figures (a
    forward-mode tangent on an AVX-512 CPU may still differ in its last bit between batch
    sizes: 9e-8 relative in the tuner's gradient on an Intel Xeon, tests/test_scale.py). So a share
    of one trial runs as two copies of it and its outputs' leading axes are cut back to one:
    every trial then gets what it gets in any batch of two or more, whatever the split over
    devices and processes. (So ``fn``'s outputs must be per trial along their leading axis; a
    0-d output, such as a sum over the batch, would count the copy.)"""
    leaves = jax.tree_util.tree_leaves((shared, batched))
    sizes = [int(np.shape(x)[0]) for x in jax.tree_util.tree_leaves(batched) if np.ndim(x) > 0]
    n = sizes[0] if sizes else 0
    if any(isinstance(x, jax.core.Tracer) for x in leaves) or (n_local() < 2 and n != 1):
        return [fn(*shared, *batched)]
    # Every share is cut and placed before any call: a cut of an array that lies on device 0
    # runs on device 0, and would otherwise wait there behind device 0's rollout.
    calls = []
    # One device: the share is left uncommitted, as a direct call's arguments are, so that a
    # lone trial's two copies run the very program (one compile) of any other batch of two.
    place = n_local() > 1
    for dev, part in zip(jax.local_devices(), device_shares(n)):
        pad = part.stop - part.start == 1

        def put(x, cut=False, dev=dev, part=part, pad=pad):
            if not isinstance(x, (np.ndarray, jax.Array)):
                return x
            if cut and np.ndim(x) > 0:
                x = x[part]
                if pad:
                    x = jnp.concatenate([x, x]) if isinstance(x, jax.Array) else np.concatenate([x, x])
            return jax.device_put(x, dev) if place else x
        calls.append((pad, jax.tree_util.tree_map(put, shared),
                      jax.tree_util.tree_map(lambda x: put(x, cut=True), batched)))
    jax.block_until_ready([c[1:] for c in calls])
    first = lambda out: jax.tree_util.tree_map(lambda y: y[:1] if np.ndim(y) > 0 else y, out)
    return [first(fn(*mine_shared, *mine)) if pad else fn(*mine_shared, *mine) for pad, mine_shared, mine in calls]


class jit:
    """``jax.jit(fun, static_argnums=..., **jit_kwargs)``, with two conveniences the closed
    loop's and the tuner's programs use:

    - ``compiler_options`` may be given as a function of no arguments, called at the first
      call (after the backend started: options that depend on the platform,
      :func:`pure_jax.sim.loop_compiler_options`);
    - called inside another trace (another ``jax.jit``, ``vmap``, ``jacfwd``), the function
      is ``jax.jit`` without compile options, since JAX takes compile options from the
      outermost jit alone and refuses them on a nested one.

    Each device that runs a program (:func:`over_devices` commits each share to its device)
    gets ``jax.jit``'s own executable for it: on CPU devices JAX compiles a program once per
    device it is committed to, and so does every jax.distributed process. JAX's persistent
    compilation cache (``JAX_COMPILATION_CACHE_DIR=DIR``, or
    ``jax.config.update("jax_compilation_cache_dir", DIR)``) keeps the executables between
    runs."""

    def __init__(self, fun, static_argnums=(), **jit_kwargs):
        self._static = tuple(sorted(static_argnums))
        self._fun, self._jit_kwargs = fun, jit_kwargs
        functools.update_wrapper(self, fun)

    @functools.cached_property
    def _kwargs(self) -> dict:
        """``jax.jit``'s keyword arguments, fixed at the first call."""
        kwargs = dict(self._jit_kwargs)
        if callable(kwargs.get("compiler_options")):
            kwargs["compiler_options"] = kwargs["compiler_options"]()
        return kwargs

    @functools.cached_property
    def _jitted(self):
        """``jax.jit``'s function, built at the first call."""
        return jax.jit(self._fun, static_argnums=self._static, **self._kwargs)

    @functools.cached_property
    def _nested(self):
        """``jax.jit``'s function without compile options, for calls inside another trace."""
        kwargs = {k: v for k, v in self._jit_kwargs.items() if k != "compiler_options"}
        return jax.jit(self._fun, static_argnums=self._static, **kwargs)

    def __call__(self, *args):
        dynamic = [a for i, a in enumerate(args) if i not in self._static]
        if any(isinstance(x, jax.core.Tracer) for x in jax.tree_util.tree_leaves(dynamic)):
            return self._nested(*args)
        return self._jitted(*args)


def concat(outs):
    """The per-device outputs of :func:`over_devices` as one host tree (numpy), joined along
    the leading axis in device order."""
    if len(outs) == 1:
        return jax.device_get(outs[0])
    return jax.tree_util.tree_map(lambda *xs: np.concatenate([np.asarray(x) for x in xs]), *jax.device_get(outs))


def process_slice(n: int) -> slice:
    """This process's contiguous share of ``n`` items."""
    return _shares(n, jax.process_count())[jax.process_index()]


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
