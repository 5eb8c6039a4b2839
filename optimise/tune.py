"""`pure-jax tune`: shared-controller parameters per user group or per rider.

Two optimisers over the same bounded parametrisation ``value = lo + (hi - lo) *
sigmoid(z)`` (so no step, and no exported value, can leave the node's range):

- ``grad``: forward-mode sensitivities (``jax.jacfwd`` through the unrolled closed
  loop, as DiffTune) of the *smooth* objective, Adam steps from optax, and a
  temperature schedule that takes the relaxed controller toward the exact one.
- ``es``: CMA-ES from evosax (ask / tell) on the *exact* objective.

Each step draws fresh trial noise from ``fold_in(seed, step)``, so a run is a
pure function of its seed; the optimiser state is checkpointed after every step
(atomically), and ``--resume`` continues from it to the same end result.
Held-out riders and courses (never seen in training) score the defaults and the
tuned values at the end.

Scale-out: every batch of trials is sharded over the local devices, and under
``jax.distributed`` (``--coordinator``, ``--num-processes``, ``--process-id``) split
between processes: each runs its share of every batch and the objective's sums
(and the gradient's) are added over processes, so every process takes the same
steps; process 0 writes the checkpoints and the outputs (``--resume`` over several hosts
therefore needs ``--out`` on a filesystem they share).
"""
from __future__ import annotations

import dataclasses
import datetime
import hashlib
import os
import pickle
import sys
import time
from typing import Any, Sequence

import jax
import jax.numpy as jnp
import numpy as np
from tqdm.auto import tqdm

from optimise import objective, trials
from pure_jax import __version__
from pure_jax import params as P
from pure_jax import shard, sim
from pure_jax.errors import InputError
from pure_jax.rider import profile as rider_profile
from pure_jax.world import course as world_course


@dataclasses.dataclass(frozen=True)
class TuneConfig:
    """Sizes of a tuning job. The defaults finish within 10 minutes on 2 cores."""

    steps: int = 12
    riders: int = 6                 # training riders
    train_courses: tuple = ("gen:st:1", "gen:zz:2", "gen:st:3", "gen:narrowing:3", "gen:st:5", "gen:zz:6")
    courses_per_step: int = 2       # courses per step (rotating through train_courses)
    heldout_riders: int = 16
    heldout_courses: tuple = ("st_wide", "st_narrow", "zz_wide", "zz_narrow", "gen:st:101", "gen:zz:102")
    heldout_trials: int = 1
    max_seconds: float = 50.0       # training horizon; held-out trials get the evaluation horizon (60 s)
    popsize: int = 6                # CMA-ES
    es_sigma: float = 0.6           # in z units
    lr: float = 0.1                 # Adam, in z units
    temperature0: float = 0.05      # temperature of the smooth controller at step 0 (1 = 1 m, 1 M, ...) ...
    temperature1: float = 0.005     # ... and at the last step (geometric schedule toward the exact form)
    eval_every: int = 4             # exact objective on the monitor batch, every so many steps

    @classmethod
    def quick(cls) -> "TuneConfig":
        return cls(steps=3, riders=3, train_courses=("training", "gen:st:1"), courses_per_step=2, heldout_riders=3,
                   heldout_courses=("st_narrow", "zz_narrow"), heldout_trials=1, max_seconds=30.0, popsize=4,
                   eval_every=3)


def to_values(z, names: Sequence[str]):
    lo = jnp.array([P.LIVE_PARAMS[n].lo for n in names])
    hi = jnp.array([P.LIVE_PARAMS[n].hi for n in names])
    return lo + (hi - lo) * jax.nn.sigmoid(z)


def from_values(values: dict, names: Sequence[str]) -> np.ndarray:
    out = []
    for n in names:
        spec = P.LIVE_PARAMS[n]
        u = (values[n] - spec.lo) / (spec.hi - spec.lo)
        u = float(np.clip(u, 1e-3, 1 - 1e-3))
        out.append(np.log(u / (1 - u)))
    return np.asarray(out, np.float32)


def export_values(z, names, base: dict) -> dict:
    """Finite, in range, rounded to 4 decimals (still in range: the bounds have fewer)."""
    v = np.asarray(to_values(jnp.asarray(z), names), np.float64)
    out = dict(base)
    for n, x in zip(names, v):
        spec = P.LIVE_PARAMS[n]
        out[n] = float(np.clip(round(float(x), 4), spec.lo, spec.hi))
    return P.validate(out)


def params_from_z(z, names, base: dict) -> P.ControllerParams:
    vals = to_values(z, names)
    full = dict(P.complete(base))
    for i, n in enumerate(names):
        full[n] = vals[..., i]
    return P.ControllerParams(**full)


def _course_specs(names):
    specs = []
    for n in names:
        if n.startswith("gen:"):
            _, family, seed = n.split(":")
            specs.append(world_course.generate_course(int(seed), family))
        else:
            specs.append(world_course.load_course(n))
    return specs


MONITOR = -1  # the step index that names the monitor batch


class Problem:
    """The training and held-out trials of one tuning job, and their compiled objective."""

    def __init__(self, cfg: TuneConfig, profiles, names, base, weights: objective.Weights, seed: int,
                 heldout_profiles=None):
        self.cfg, self.names, self.base, self.w, self.seed = cfg, tuple(names), dict(base), weights, seed
        self.sim_cfg = sim.SimConfig(max_seconds=cfg.max_seconds)
        # the gradient steps run the smooth controller alone: the schedule never reaches T = 0
        self.smooth_cfg = dataclasses.replace(self.sim_cfg, smooth_only=True)
        self.profiles = profiles
        self.n_riders = int(np.shape(profiles.weight_kg)[0])
        self.train_specs = _course_specs(cfg.train_courses)
        self.heldout_specs = _course_specs(cfg.heldout_courses)  # evaluate() stacks these itself
        self.train_courses = world_course.stack_courses(self.train_specs)
        self.heldout_profiles = heldout_profiles if heldout_profiles is not None else profiles
        self._refs: dict[int, Any] = {}

    # -- trial batches ---------------------------------------------------------------
    def _sc_table(self, course_indices, trial: int) -> trials.TrialTable:
        """Every training rider on each of ``course_indices``, shared control on, rider-major."""
        r, c = np.meshgrid(np.arange(self.n_riders), np.asarray(course_indices), indexing="ij")
        r, c = r.ravel(), c.ravel()
        return trials.TrialTable(r, c, np.full_like(r, trial), np.full_like(r, sim.MODE_SC))

    def step_table(self, step: int) -> trials.TrialTable:
        """Every training rider on ``courses_per_step`` courses, rotating with the step."""
        n_c = len(self.train_specs)
        chosen = [(step * self.cfg.courses_per_step + j) % n_c for j in range(min(self.cfg.courses_per_step, n_c))]
        return self._sc_table(chosen, step)

    def monitor_table(self) -> trials.TrialTable:
        """A fixed batch (every training rider on every training course) on which every
        method's iterates are scored with the exact objective, comparably."""
        return self._sc_table(np.arange(len(self.train_specs)), 10_000)

    def keys(self, table):
        return trials.trial_keys(self.seed * 1000003, table)

    def local(self, table: trials.TrialTable) -> trials.TrialTable:
        """This process's share of ``table`` (all of it without ``jax.distributed``): each process
        runs its own trials of every batch, and the objective's sums are added up over processes."""
        mine = shard.process_slice(len(table.rider))
        return trials.TrialTable(*(np.asarray(x)[mine] for x in table))

    def reference(self, step: int, table) -> objective.Reference:
        """No-shared-control figures of the same trials (independent of the tuned parameters)."""
        if step not in self._refs:
            res = sim.batched_rollout(self.sim_cfg, P.controller_params(self.base),
                                      jnp.full(len(table.rider), sim.MODE_NO_SC, jnp.int32),
                                      trials.take(self.profiles, table.rider),
                                      trials.take(self.train_courses, table.course), self.keys(table))
            res = jax.device_get(res)._asdict()
            self._refs[step] = objective.make_reference(res, table.course)
        return self._refs[step]

    # -- objectives --------------------------------------------------------------------
    def monitor(self, z) -> float:
        return float(self.exact_population(jnp.asarray(z)[None], MONITOR)[0][0])

    def smooth_value_and_grad(self, z, step: int, temperature: float):
        """(smooth objective, its gradient in z, exact objective of the same rollouts, mean Ci)
        on the step's trials. Each process runs its share of them, each local device its share
        of that (:func:`pure_jax.shard.over_devices`); every trial's terms are gathered and
        added up in trial order, so the figures do not depend on the device or process count."""
        table = self._smooth_table(step, temperature)
        run = lambda zz, t, *a: _smooth_vg(self.smooth_cfg, self.names, _freeze(self.base), self.w, zz, *a, t)
        total, valid, jac, total_exact, ci = self._trial_parts(
            run, (jnp.asarray(z), jnp.float32(temperature)), step, table, (0, 0, (0, len(self.names)), 0, 0))
        den = max(float(valid.sum()), 1.0)
        return float(total.sum()) / den, jac.sum(0) / den, float(total_exact.sum()) / den, float(ci.mean())

    def smooth_value(self, z, step: int, temperature: float) -> float:
        """The smooth objective of :meth:`smooth_value_and_grad` alone (no gradient), split
        over devices and processes the same way."""
        table = self._smooth_table(step, temperature)
        run = lambda zz, t, *a: _smooth_value(self.smooth_cfg, self.names, _freeze(self.base), self.w, zz, *a, t)
        total, valid = self._trial_parts(run, (jnp.asarray(z), jnp.float32(temperature)), step, table, (0, 0))
        return float(total.sum()) / max(float(valid.sum()), 1.0)

    def _smooth_table(self, step: int, temperature: float) -> trials.TrialTable:
        """This process's share of the step's trials, for the smooth objective (temperature > 0)."""
        if not temperature > 0:
            raise ValueError(f"the smooth objective needs a temperature > 0, got {temperature}")
        return self.local(self.step_table(step))

    def exact_population(self, zs, step: int):
        """Exact objective (P,) of each candidate in ``zs`` (P, d) on the step's trials
        (``step = MONITOR``: on the monitor batch), and each one's mean Ci (P,), split and
        added up as :meth:`smooth_value_and_grad` does."""
        table = self.local(self.monitor_table() if step == MONITOR else self.step_table(step))
        n_pop = int(np.shape(zs)[0])
        run = lambda zz, *a: _exact_population(self.sim_cfg, self.names, _freeze(self.base), self.w, zz, *a)
        total, valid, ci = self._trial_parts(run, (jnp.asarray(zs),), step, table, ((0, n_pop),) * 3)
        return total.sum(0) / np.maximum(valid.sum(0), 1.0), ci.mean(0)

    def _trial_parts(self, run, shared, step: int, table, empty_shapes):
        """Every trial's terms, ``run(*shared, profiles, courses, keys, reference)`` over
        ``table`` (this process's trials, each local device running its share), gathered from
        every process in trial order, as float64. A process with no trials (more processes than
        trials) adds empty float32 arrays of ``empty_shapes``."""
        if len(table.rider):
            parts = shard.concat(shard.over_devices(run, shared, self._inputs(step, table)))
        else:
            parts = tuple(np.zeros(shape, np.float32) for shape in empty_shapes)
        return tuple(np.asarray(x, np.float64) for x in shard.gather(tuple(parts)))

    def _inputs(self, step: int, table):
        """(profiles, courses, keys, no-shared-control reference) of ``table``'s trials."""
        return (trials.take(self.profiles, table.rider), trials.take(self.train_courses, table.course),
                self.keys(table), self.reference(step, table))

    def heldout(self, values: dict, progress=True) -> dict:
        """Defaults-style report (sc and no_sc) of ``values`` on held-out riders and courses."""
        from optimise.evaluate import evaluate
        out, _, _ = evaluate(sim.SimConfig(), values, self.heldout_profiles, self.heldout_specs,
                             self.cfg.heldout_trials, self.seed + 4242, progress=progress)
        return out


def _writer() -> bool:
    """Whether this process writes files (the only one, or process 0 of a jax.distributed job)."""
    return jax.process_index() == 0


def _freeze(d: dict):
    return tuple(sorted(d.items()))


def _sc_results(sim_cfg, names, base, z, prof, courses, keys, temperature):
    params = params_from_z(z, names, dict(base))
    n = keys.shape[0]
    res = sim.batched_rollout(sim_cfg, params, jnp.full(n, sim.MODE_SC, jnp.int32), prof, courses, keys, temperature)
    return res._asdict()


def _smooth_vg_impl(sim_cfg, names, base, w, z, prof, courses, keys, ref, temperature):
    """Each trial's part of the smooth objective's mean and its gradient in z: (weighted smooth
    sum (n,), valid (n,), its Jacobian (n, d), weighted exact sum (n,), Ci (n,)). The host adds
    them up in trial order (:meth:`Problem.smooth_value_and_grad`); forward mode yields every
    trial's gradient row at the cost of their sum's (the count of valid trials is piecewise
    constant in z)."""
    def f(zz):
        res = _sc_results(sim_cfg, names, base, zz, prof, courses, keys, temperature)
        valid = 1.0 - res["diverged"]
        total, valid = objective.per_trial(objective.smooth_terms(res, ref, w, sim_cfg.max_seconds), w, valid)
        total_exact, _ = objective.per_trial(objective.exact_terms(res, ref), w, valid)
        return total, (total, valid, total_exact, res["Ci"])
    jac, (total, valid, total_exact, ci) = jax.jacfwd(f, has_aux=True)(z)
    return total, valid, jac, total_exact, ci


def _smooth_value_impl(sim_cfg, names, base, w, z, prof, courses, keys, ref, temperature):
    """:func:`_smooth_vg_impl`'s smooth objective alone, without its gradient: (weighted smooth
    sum (n,), valid (n,)). What one evaluation of the gradient steps' objective costs
    (``pure-jax bench``'s tuner-step ratio)."""
    res = _sc_results(sim_cfg, names, base, z, prof, courses, keys, temperature)
    return objective.per_trial(objective.smooth_terms(res, ref, w, sim_cfg.max_seconds), w, 1.0 - res["diverged"])


_smooth_value = shard.jit(_smooth_value_impl, static_argnums=(0, 1, 2, 3))


# (the compile options depend on the backend: shard.jit asks for them at the first call)
_smooth_vg = shard.jit(_smooth_vg_impl, static_argnums=(0, 1, 2, 3), compiler_options=sim.gradient_compiler_options)


def _exact_population_impl(sim_cfg, names, base, w, zs, prof, courses, keys, ref):
    """Each trial's part of each candidate's exact objective: (weighted sum (n, P), valid
    (n, P), Ci (n, P)), trial-major, for the host to add up in trial order."""
    n_pop, n = zs.shape[0], keys.shape[0]
    z_all = jnp.repeat(zs, n, axis=0)
    tile = lambda t: jax.tree_util.tree_map(lambda x: jnp.tile(x, (n_pop,) + (1,) * (x.ndim - 1)), t)
    res = _sc_results(sim_cfg, names, base, z_all, tile(prof), tile(courses), tile(keys), jnp.float32(0.0))
    ref_all = objective.Reference(jnp.tile(ref.Tc, n_pop), jnp.tile(ref.lag, n_pop))
    total, valid = objective.per_trial(objective.exact_terms(res, ref_all), w, 1.0 - res["diverged"])
    return tuple(x.reshape(n_pop, n).T for x in (total, valid, res["Ci"]))


_exact_population = shard.jit(_exact_population_impl, static_argnums=(0, 1, 2, 3),
                              compiler_options=sim.loop_compiler_options)


# -- checkpoints -----------------------------------------------------------------------
def _ckpt_path(out_dir, stem):
    return os.path.join(out_dir, f".{stem}.checkpoint.pkl")


def save_checkpoint(path, state: dict) -> None:
    from pure_jax.fileio import atomic_path
    leaves, _ = jax.tree_util.tree_flatten(state["opt"])
    blob = dict(state, opt=[np.asarray(x) for x in leaves])
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            pickle.dump(blob, f)


def load_checkpoint(path, opt_template) -> dict | None:
    if not os.path.exists(path):
        return None
    try:
        with open(path, "rb") as f:
            blob = pickle.load(f)
    except Exception as e:  # noqa: BLE001 - a corrupt checkpoint is an input error
        raise InputError(path, "", f"unreadable checkpoint ({type(e).__name__}); delete it to start afresh") from None
    treedef = jax.tree_util.tree_structure(opt_template)
    blob["opt"] = jax.tree_util.tree_unflatten(treedef, [jnp.asarray(x) for x in blob["opt"]])
    return blob


def run_method(problem: Problem, method: str, out_dir: str, stem: str, resume: bool, progress: bool = True) -> dict:
    """Runs one optimiser to completion (resuming from its checkpoint if asked)."""
    import optax
    from evosax.algorithms import CMA_ES

    cfg, names = problem.cfg, problem.names
    z0 = jnp.asarray(from_values(P.complete(problem.base), names))
    fingerprint = hashlib.sha256(repr((dataclasses.asdict(cfg), names, method, problem.seed, stem,
                                       sorted(problem.base.items()), tuple(problem.w))).encode()).hexdigest()[:16]
    if method == "grad":
        opt = optax.adam(cfg.lr)
        opt_state = opt.init(z0)
    else:
        es = CMA_ES(population_size=cfg.popsize, solution=z0)
        es_params = es.default_params.replace(std_init=cfg.es_sigma)
        opt_state = es.init(jax.random.key(problem.seed), z0, es_params)
    state = {"step": 0, "z": np.asarray(z0), "opt": opt_state, "history": [], "rollouts": 0,
             "fingerprint": fingerprint, "monitor0": None}
    path = _ckpt_path(out_dir, f"{stem}.{method}")
    if resume:
        loaded = load_checkpoint(path, opt_state)
        if loaded is not None and loaded.get("fingerprint") == fingerprint:
            state = loaded
            print(f"resuming {method} from step {state['step']} ({path})", file=sys.stderr)
        elif loaded is not None:
            print(f"checkpoint {path} is for another job; starting afresh", file=sys.stderr)
    if state["monitor0"] is None:
        state["monitor0"] = problem.monitor(z0)  # the node's defaults on the monitor batch
    bar = tqdm(total=cfg.steps, initial=state["step"], desc=f"tune {stem} [{method}]", unit="step",
               disable=not (progress and _writer()))
    n_per_step = problem.n_riders * min(cfg.courses_per_step, len(problem.train_specs))
    while state["step"] < cfg.steps:
        k = state["step"]
        t0 = time.perf_counter()
        if method == "grad":
            frac = k / max(cfg.steps - 1, 1)
            temp = cfg.temperature0 * (cfg.temperature1 / cfg.temperature0) ** frac
            value, grad, exactish, ci = problem.smooth_value_and_grad(jnp.asarray(state["z"]), k, temp)
            grad = jnp.where(jnp.isfinite(grad), grad, 0.0)
            updates, new_opt = opt.update(grad, state["opt"], jnp.asarray(state["z"]))
            z_new = optax.apply_updates(jnp.asarray(state["z"]), updates)
            entry = {"step": k, "smooth": float(value), "objective": float(exactish), "Ci": float(ci),
                     "temperature": float(temp), "rollouts": state["rollouts"] + n_per_step}
            rollouts = n_per_step
        else:
            key = jax.random.fold_in(jax.random.key(problem.seed), k)
            pop, ask_state = es.ask(key, state["opt"], es_params)
            fit, ci = problem.exact_population(pop, k)
            fit = jnp.where(jnp.isfinite(fit), fit, 1e6)
            new_opt, _ = es.tell(key, pop, fit, ask_state, es_params)
            z_new = new_opt.mean
            best = int(jnp.argmin(fit))
            entry = {"step": k, "objective": float(fit[best]), "mean_objective": float(jnp.mean(fit)),
                     "Ci": float(ci[best]), "rollouts": state["rollouts"] + n_per_step * cfg.popsize}
            rollouts = n_per_step * cfg.popsize
        if (k + 1) % cfg.eval_every == 0 or k + 1 == cfg.steps:
            entry["monitor"] = problem.monitor(z_new)  # exact objective of the new iterate, fixed batch
        entry["seconds"] = time.perf_counter() - t0
        entry["values"] = {n: float(v) for n, v in zip(names, np.asarray(to_values(jnp.asarray(z_new), names)))}
        state = dict(state, step=k + 1, z=np.asarray(z_new), opt=new_opt, rollouts=state["rollouts"] + rollouts,
                     history=state["history"] + [entry])
        if _writer():
            save_checkpoint(path, state)
        bar.set_postfix(objective=f"{entry['objective']:.3f}", Ci=f"{entry['Ci']:.2f}")
        bar.update(1)
    bar.close()
    return state


def convergence_figure(histories: dict, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from pure_jax.fileio import atomic_path
    fig, ax = plt.subplots(figsize=(6, 4))
    for method, (start, hist) in histories.items():
        pts = [(0, start)] + [(h["rollouts"], h["monitor"]) for h in hist if "monitor" in h]
        ax.plot(*zip(*pts), "o-", label={"grad": "gradient (smooth loop, optax Adam)",
                                         "es": "CMA-ES (evosax, exact loop)"}[method])
    ax.set_xlabel("rollouts spent (optimisation trials)")
    ax.set_ylabel("exact objective, fixed monitor batch (lower is better)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def tune_one(stem: str, group: str, profiles, heldout_profiles, args, cfg: TuneConfig, names, out_dir,
             progress=True) -> dict:
    base = P.defaults()
    weights = objective.parse_weights(getattr(args, "weights", None) or "", objective.GROUP_WEIGHTS[group])
    problem = Problem(cfg, profiles, names, base, weights, args.seed, heldout_profiles)
    methods = ("grad", "es") if args.method == "both" else (args.method,)
    t0 = time.perf_counter()
    states = {m: run_method(problem, m, out_dir, stem, args.resume, progress) for m in methods}
    # Export the best final iterate on the monitor batch; the defaults stay if nothing beat them.
    finals = {m: states[m]["history"][-1]["monitor"] for m in methods}
    main_method = min(finals, key=finals.get)
    tuned = export_values(states[main_method]["z"], names, base)
    if finals[main_method] >= states[main_method]["monitor0"]:
        print(f"{stem}: no method beat the defaults on the monitor batch; exporting the defaults", file=sys.stderr)
        tuned = P.validate(dict(base))
        main_method = "defaults"
    print(f"{stem}: held-out evaluation (defaults vs tuned)...", file=sys.stderr)
    before = problem.heldout(base, progress and _writer())
    after = problem.heldout(tuned, progress and _writer())
    elapsed = time.perf_counter() - t0
    provenance = {
        "group": group, "rider": stem if stem != group else None, "method": main_method, "methods_run": list(methods),
        "tuned_names": list(names), "seed": args.seed, "objective": objective.__doc__.strip().splitlines()[0],
        "weights": weights._asdict(), "config": dataclasses.asdict(cfg), "software": f"pure-jax {__version__}",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "heldout": {"defaults": before, "tuned": after}, "history": {m: s["history"] for m, s in states.items()},
        "rollouts": {m: s["rollouts"] for m, s in states.items()}, "wall_seconds": elapsed,
        "monitor": {"defaults": states[methods[0]]["monitor0"], **finals},
    }
    ci0, ci1 = before["sc"]["Ci"], after["sc"]["Ci"]
    tc0, tc1 = before["sc"]["Tc"], after["sc"]["Tc"]
    header = [f"pure-jax tuned parameters · {'rider ' + stem if stem != group else 'group ' + group} · "
              f"method {main_method} · seed {args.seed}",
              f"held-out Ci {ci0:.2f} -> {ci1:.2f}, Tc {tc0:.1f} -> {tc1:.1f} s (defaults -> tuned, shared control)",
              f"pure-jax {__version__}, {provenance['date']}; full provenance in {stem}.json"]
    if not _writer():   # with jax.distributed every process has the same result; process 0 writes it
        return provenance
    # Only the tuned names (others are the node's defaults) go into the node's file.
    P.write_params(os.path.join(out_dir, f"{stem}.yaml"), {n: tuned[n] for n in names}, provenance, header)
    convergence_figure({m: (s["monitor0"], s["history"]) for m, s in states.items()},
                       os.path.join(out_dir, f"{stem}_convergence.png"))
    for m in methods:
        try:
            os.remove(_ckpt_path(out_dir, f"{stem}.{m}"))
        except FileNotFoundError:
            pass
    print(f"{stem}: " + ", ".join(f"{n} {tuned[n]:.4g}" for n in names))
    print(f"{stem}: held-out (shared control) Ci {ci0:.2f} -> {ci1:.2f}, Tc {tc0:.1f} -> {tc1:.1f} s, "
          f"intrusiveness {before['sc']['intrusiveness']:.3f} -> {after['sc']['intrusiveness']:.3f}; "
          f"no shared control Ci {before['no_sc']['Ci']:.2f}")
    return provenance


def main(args) -> int:
    names = tuple(args.params or P.DEFAULT_TUNED)
    for n in names:
        if n not in P.LIVE_PARAMS:
            raise InputError("--params", n, f"unknown parameter (choose from {', '.join(P.LIVE_PARAMS)})")
    if len(set(names)) != len(names):
        raise InputError("--params", "", "a parameter is named twice")
    objective.parse_weights(args.weights or "", objective.GROUP_WEIGHTS[args.group])  # refuse a bad flag early
    cfg = TuneConfig.quick() if args.quick else TuneConfig()
    if args.steps is not None:
        if args.steps < 1:
            raise InputError("--steps", "", f"must be at least 1, got {args.steps}")
        cfg = dataclasses.replace(cfg, steps=args.steps)
    if args.per_rider and not args.riders_file:
        raise InputError("--per-rider", "", "needs --riders-file")
    os.makedirs(args.out, exist_ok=True)
    key = jax.random.key(args.seed)
    if args.riders_file:
        ids, profiles = rider_profile.load_riders_csv(args.riders_file)
        if args.per_rider:
            for i, rid in enumerate(ids):
                one = jax.tree_util.tree_map(lambda x: jnp.repeat(jnp.asarray(x)[i:i + 1], 2, axis=0), profiles)
                tune_one(rid, "abu" if int(profiles.group[i]) == 0 else "mwcu", one, one, args, cfg, names, args.out)
            return 0
        tune_one(args.group, args.group, profiles, profiles, args, cfg, names, args.out)
        return 0
    train = rider_profile.sample_population(jax.random.fold_in(key, 1), args.group, cfg.riders)
    held = rider_profile.sample_population(jax.random.fold_in(key, 2), args.group, cfg.heldout_riders)
    tune_one(args.group, args.group, train, held, args, cfg, names, args.out)
    if _writer():
        print(f"wrote {os.path.join(args.out, args.group + '.yaml')} and .json")
    return 0
