"""Scale-out: the trial batch axis over every local device, and over hosts.

Within one process, :func:`over_devices` gives each local device a contiguous share of the
trials and runs on it the very program one device would run on its share (dispatched to
all before any is awaited, so the devices run together; on CPU devices compiled once and
loaded onto the others, :class:`jit`). The
rollout is embarrassingly parallel, and a trial's figures do not depend on which other
trials share its batch (tests/test_scale.py), so results are bit-identical to one device.
(Nor, with the exact controller, on its size: ``python -m bench.batch_dependence``; the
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

import collections
import functools
import hashlib
import io
import warnings
import zlib

import jax
import jax.numpy as jnp
import numpy as np


def initialize(coordinator: str, num_processes: int, process_id: int) -> None:
    """``jax.distributed.initialize`` with CPU collectives that work across processes (gloo)."""
    # Only CPU collectives read this; asking for the backend here would start it too early.
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    jax.distributed.initialize(coordinator_address=coordinator, num_processes=num_processes, process_id=process_id)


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
    or with one device and other than one trial, this is ``[fn(*shared, *batched)]``. Where
    ``fn`` calls a :class:`jit` function (the closed loop's and the tuner's programs do), each
    program compiles once for all the devices.

    A trial run alone rounds otherwise in the last bits than in a batch of two or more (its
    figures and its forward-mode tangents: 1e-7 relative seen in one physics step, 1.8e-6 in
    the tuner's gradient with a process of one trial; presumably XLA compiles the size-1 axis
    away), while batches of two and more agree: bit for bit for the closed loop's figures (a
    forward-mode tangent on an AVX-512 CPU may still differ in its last bit between batch
    sizes: 9e-8 relative in the tuner's gradient, session 14, tests/test_scale.py). So a share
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


#: How many XLA compiles :class:`jit` functions made in this process for several devices
#: (``"compiled"``), how many devices loaded another local device's executable instead
#: (``"loaded"``), how many programs came compiled from another jax.distributed process
#: (``"received"``), and how many devices compiled their own because loading or receiving
#: failed (``"fallback"``).
COMPILE_COUNTS = collections.Counter()


class jit:
    """``jax.jit(fun, static_argnums=..., **jit_kwargs)`` that compiles each program once per
    process however many CPU devices run it.

    Why: :func:`over_devices` runs the one-device program on every local device, committed
    there, and ``jax.jit`` compiles a program committed to another device anew (on CPU the
    persistent cache's key holds the device too), so on 2 CPU devices every program compiled
    twice. The first device to call a program compiles it (ahead of time, the very
    executable ``jax.jit`` would build); every other device loads that executable, serialised
    and bound to itself (1.6 s for the closed loop's 3.3 MB). The same binary runs on every
    device, so the figures are the first device's bit for bit. Measured on a 2-core Xeon
    (session 15): the closed loop's first call on 2 devices 25 s against 44 s, and the
    default tuning job 7 min 58 s against 11 min 45 s (XLA compilation 160 s against 377 s),
    with the same results.

    Calls that are not the multi-device case (one device, uncommitted or traced arguments,
    arguments on several devices, a platform other than CPU, where each device may need its
    own binary) are ``jax.jit``'s own calls. Static arguments are positional only and come
    first in the key, by value; the others by pytree structure and abstract value. Loading
    uses JAX's executable pickling with its device references remapped (private API of jax
    0.10); if it fails, the device compiles its own program and a warning says so.

    Across jax.distributed processes the same holds: the first process to ask for a program
    compiles it and publishes it in the coordination service's key-value store, and the
    others, lowering the same program, wait for it and load it instead of compiling it too
    (JAX's ``jax_share_binary_between_hosts`` does this for programs that span processes
    only; ours run on one device each). Only processes on like CPUs share
    (:func:`_share_key`). tests/test_scale.py counts it in two processes on loopback."""

    def __init__(self, fun, static_argnums=(), **jit_kwargs):
        self._static = tuple(sorted(static_argnums))
        self._fun, self._jit_kwargs = fun, jit_kwargs
        self._programs: dict = {}   # key -> {device: jax.stages.Compiled}, first compiled first
        self._blobs: dict = {}      # key -> the program's serialised executable (bytes)
        functools.update_wrapper(self, fun)

    @functools.cached_property
    def _kwargs(self) -> dict:
        """``jax.jit``'s keyword arguments, fixed at the first call: ``compiler_options`` may be
        given as a function of no arguments, called then (after the backend started: options
        that depend on the platform, :func:`pure_jax.sim.loop_compiler_options`)."""
        kwargs = dict(self._jit_kwargs)
        if callable(kwargs.get("compiler_options")):
            kwargs["compiler_options"] = kwargs["compiler_options"]()
        return kwargs

    @functools.cached_property
    def _jitted(self):
        """``jax.jit``'s function, built at the first call."""
        return jax.jit(self._fun, static_argnums=self._static, **self._kwargs)

    @property
    def _options(self) -> str:
        """The jit options' repr: part of a program's name across processes."""
        return repr(sorted(self._kwargs.items()))

    @functools.cached_property
    def _nested(self):
        """``jax.jit``'s function without compile options, for calls inside another jit (JAX
        takes compile options from the outermost jit alone, and refuses them on a nested one)."""
        kwargs = {k: v for k, v in self._jit_kwargs.items() if k != "compiler_options"}
        return jax.jit(self._fun, static_argnums=self._static, **kwargs)

    def __call__(self, *args):
        dynamic = [a for i, a in enumerate(args) if i not in self._static]
        if any(isinstance(x, jax.core.Tracer) for x in jax.tree_util.tree_leaves(dynamic)):
            return self._nested(*args)
        device = _sole_committed_cpu_device(dynamic) if n_local() > 1 else None
        if device is None:
            return self._jitted(*args)
        key = (tuple(args[i] for i in self._static), jax.tree_util.tree_structure(dynamic),
               tuple(_abstract(x) for x in jax.tree_util.tree_leaves(dynamic)))
        per_device = self._programs.setdefault(key, {})
        if device not in per_device:
            compiled = self._rebind(key, device) if per_device else None
            if compiled is None:
                compiled = self._compile(key, args, device)
            else:
                COMPILE_COUNTS["loaded"] += 1
            per_device[device] = compiled
        return per_device[device](*dynamic)

    def _blob(self, key) -> bytes:
        """The program's executable, serialised (once: and an executable loaded from a blob
        cannot be serialised again, its code would be missing)."""
        if key not in self._blobs:
            self._blobs[key] = _serialize(next(iter(self._programs[key].values())))
        return self._blobs[key]

    def _rebind(self, key, device):
        """The program's executable bound to ``device``, or None if that fails."""
        first = next(iter(self._programs[key].values()))
        try:
            blob = self._blob(key)
        except Exception as e:  # noqa: BLE001
            _fallback(f"could not serialise a compiled program ({type(e).__name__}: {e})")
            return None
        return _load(blob, first, device)

    def _compile(self, key, args, device):
        """The program for ``device``: compiled here or, in a jax.distributed run, by the first
        process to ask for it and received from that process (:func:`_share_key`)."""
        lowered = self._jitted.lower(*args)
        client = _distributed_client()
        name = _share_key(lowered, self._options) if client is not None else None
        if name is not None and client.key_value_increment(name + "/claims", 1) > 1:
            blob = _receive(client, name)
            compiled = None if blob is None else _load(blob, lowered, device)
            if compiled is not None:
                self._blobs[key] = blob
                COMPILE_COUNTS["received"] += 1
                return compiled
            name = None   # compiled here, for this process alone
        try:
            compiled = lowered.compile()
        except BaseException:
            if name is not None:   # the others compile their own (and likely fail alike) rather than wait
                client.key_value_set_bytes(name, zlib.compress(b""))
            raise
        COMPILE_COUNTS["compiled"] += 1
        if name is not None:
            try:
                blob = self._blobs[key] = _serialize(compiled)
            except Exception:  # noqa: BLE001: an empty blob tells the others to compile their own
                blob = b""
            client.key_value_set_bytes(name, zlib.compress(blob))
        return compiled


def _serialize(compiled) -> bytes:
    from jax.experimental import serialize_executable
    return serialize_executable.serialize(compiled)[0]


def _load(blob: bytes, stage, device):
    """The serialised executable ``blob`` (:func:`_serialize`) bound to ``device``, or None if
    that fails (:func:`_fallback`). ``stage`` (the program's ``Lowered`` or a ``Compiled`` of
    it) gives its argument and output trees, which the blob does not hold."""
    try:
        unloaded, args_info, no_kwargs = _unpickle_onto(blob, device)
        in_tree = jax.tree_util.tree_structure(stage.args_info)
        return jax.stages.Compiled(unloaded.load(), [], in_tree.unflatten(args_info), stage.out_tree,
                                   no_kwargs=no_kwargs)
    except Exception as e:  # noqa: BLE001: any failure here means "compile it instead"
        _fallback(f"could not load a compiled program onto {device} ({type(e).__name__}: {e})")
        return None


def _fallback(why: str) -> None:
    """Counts a device that compiles its own program after all; warns the first time."""
    if not COMPILE_COUNTS["fallback"]:
        warnings.warn(f"pure_jax.shard.jit: {why}; each device compiles its own", stacklevel=5)
    COMPILE_COUNTS["fallback"] += 1


#: How long a process waits for another one's compiled program (ms): as long as it waits for
#: the others at :func:`gather`, since the other process is compiling the same program.
SHARE_WAIT_MS = 30 * 60 * 1000


def _distributed_client():
    """jax.distributed's client when this process is one of several, else None."""
    from jax._src import distributed
    return distributed.global_state.client if jax.process_count() > 1 else None


@functools.cache
def _host_cpu() -> str | None:
    """The host CPU's model and feature flags (Linux's /proc/cpuinfo), or None where unknown.

    XLA:CPU compiles for the CPU it runs on (LLVM's host features), so only processes on CPUs
    of the same model and features may share a program: another CPU could lack an instruction
    it uses."""
    try:
        with open("/proc/cpuinfo") as f:
            lines = f.read().split("\n\n")[0].splitlines()
    except OSError:
        return None
    wanted = [ln for ln in lines if ln.split(":")[0].strip() in ("vendor_id", "model name", "flags", "Features")]
    return "\n".join(wanted) or None


def _share_key(lowered, options: str) -> str | None:
    """The name processes share a compiled program under: a hash of everything the executable
    depends on (the program's StableHLO, the jit options, the JAX and XLA versions and the host
    CPU), so that processes running the same program with the same shapes on like CPUs meet
    on it (the device it runs on is not part of it: the receiver binds the executable to its
    own). None where the host CPU is unknown: then every process compiles its own."""
    host = _host_cpu()
    if host is None:
        return None
    import jaxlib
    h = hashlib.sha256()
    for part in (jax.__version__, jaxlib.__version__, jax.local_devices()[0].client.platform_version, host, options,
                 lowered.as_text()):
        h.update(part.encode())
        h.update(b"\0")
    return f"pure_jax.shard.jit/{h.hexdigest()}"


def _receive(client, name: str) -> bytes | None:
    """The serialised program another process compiled and published under ``name``, or None
    (:func:`_fallback`)."""
    try:
        blob = zlib.decompress(client.blocking_key_value_get_bytes(name, SHARE_WAIT_MS))
    except Exception as e:  # noqa: BLE001: not received means "compile it here"
        _fallback(f"did not receive a compiled program from another process ({type(e).__name__}: {e})")
        return None
    if not blob:
        _fallback("the process that compiled a program could not send it")
        return None
    return blob


def _sole_committed_cpu_device(tree):
    """The one CPU device every array of ``tree`` is committed to, else None (also under a trace)."""
    arrays = [x for x in jax.tree_util.tree_leaves(tree) if isinstance(x, (jax.Array, jax.core.Tracer))]
    if not arrays or any(isinstance(x, jax.core.Tracer) or not x.committed for x in arrays):
        return None
    devices = {d for x in arrays for d in x.devices()}
    device = devices.pop() if len(devices) == 1 else None
    return device if device is not None and device.platform == "cpu" else None


def _abstract(x):
    """What a compiled program depends on in an argument: shape, dtype and weak type (a Python
    number: its type)."""
    if isinstance(x, (jax.Array, np.ndarray, np.generic)):
        return (np.shape(x), x.dtype, bool(getattr(x, "weak_type", False)))
    return (type(x),)


def _unpickle_onto(blob: bytes, device):
    """JAX's unpickling of a serialised executable (``serialize_executable.deserialize_and_load``'s),
    with every device it names read as ``device`` and the executable loaded with ``device`` as
    its device assignment (the pickle keeps the compiling device's)."""
    from jax._src.lib import xla_client
    from jax.experimental.serialize_executable import _JaxPjrtUnpickler

    class Onto(_JaxPjrtUnpickler):
        def persistent_load(self, pid):
            if pid[0] == "device":
                return device
            if pid[0] == "exec":
                options = xla_client.CompileOptions()
                options.device_assignment = xla_client.DeviceAssignment.create(np.array([[device.id]]))
                return self.backend.deserialize_executable(pid[1], xla_client.DeviceList((device,)), options)
            return super().persistent_load(pid)
    return Onto(io.BytesIO(blob), device.client, [device]).load()


def concat(outs):
    """The per-device outputs of :func:`over_devices` as one host tree (numpy), joined along
    the leading axis in device order."""
    if len(outs) == 1:
        return jax.device_get(outs[0])
    return jax.tree_util.tree_map(lambda *xs: np.concatenate([np.asarray(x) for x in xs]), *jax.device_get(outs))


def process_slice(n: int) -> slice:
    """This process's contiguous share of ``n`` items."""
    return _shares(n, jax.process_count())[jax.process_index()]


#: How long a process waits at :func:`gather` for the others to arrive (ms).
GATHER_WAIT_MS = 30 * 60 * 1000
_gathers = [0]


def _arrive(name: str) -> None:
    """Waits until every process has reached this point (a barrier of jax.distributed's
    coordination service, with GATHER_WAIT_MS of patience).

    Why: the first cross-process collective sets up the gloo context, and gloo waits only
    30 s for the other processes' keys. A process with fewer trials reaches the first gather
    sooner; on a slow machine (session 12: three processes on 2 cores, one of them with twice
    the trials) it waited longer than that and failed with "Gloo context initialization
    failed: DEADLINE_EXCEEDED", and the others then hung until the shutdown barrier's timeout."""
    from jax._src import distributed
    client = distributed.global_state.client
    if client is not None:
        client.wait_at_barrier(name, GATHER_WAIT_MS)


def gather(tree):
    """Concatenates each process's leading-axis slice, in process order, on every process."""
    if jax.process_count() == 1:
        return tree
    from jax.experimental import multihost_utils
    # every process makes the same gathers in the same order: the count names the barrier
    _gathers[0] += 1
    _arrive(f"pure_jax.shard.gather.{_gathers[0]}")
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
