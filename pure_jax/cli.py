"""The ``pure-jax`` command line.

Every sub-command is declared here (flags and help) and implemented in the module
that owns the work, imported only when that command runs, so ``--help`` is fast
and one command's imports never slow another. Bad input ends with a one-line
``pure-jax: error: FILE: FIELD: PROBLEM`` and exit status 2, never a traceback.
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys


def _add_replay(sub):
    p = sub.add_parser("replay", help="run the onboard-faithful controller over a controller log",
                       description="Runs a recorded controller log (NPZ: ranges, angle_min, angle_increment, usr_cmd, "
                                   "odom_vel) through the exact onboard controller and writes its outputs (NPZ).")
    p.add_argument("log", help="controller log, NPZ (formats.md)")
    p.add_argument("--params", help="parameter YAML (any subset of the node's live names; others take defaults)")
    p.add_argument("--out", required=True, help="output NPZ: vel_cmd, force_ideal, force_corrected, force_smoothed, alarm")
    p.add_argument("--mode", type=int, default=3, choices=range(4), metavar="{0,1,2,3}",
                   help="smc_mode: 0 off, 1 alarm only, 2 speed assistance, 3 assistance and alarm (default 3)")
    p.set_defaults(handler="pure_jax.papf.replay:main")


def _add_scan(sub):
    p = sub.add_parser("scan", help="simulated obstacle scan from one pose",
                       description="Ray-casts the robot's near-360-degree scan against a course's boxes, noise off.")
    p.add_argument("--course", required=True, help="course YAML, or the name of a built-in course")
    p.add_argument("--pose", required=True, nargs=3, type=float, metavar=("X", "Y", "YAW"),
                   help="robot centre (m) and heading (rad) in the course frame")
    p.add_argument("--beams", type=int, default=360, help="number of beams over the full circle (default 360)")
    p.add_argument("--json", required=True, help="output JSON: angle_min, angle_increment, ranges")
    p.set_defaults(handler="pure_jax.world.scan:main")


def _add_courses(sub):
    p = sub.add_parser("courses", help="list the built-in courses and draw them",
                       description="Lists the built-in courses; with --plot draws each with its route and finish line.")
    p.add_argument("--plot", help="output PNG of every built-in course (or those given with --course)")
    p.add_argument("--course", action="append", default=[], help="course YAML or built-in name (repeatable)")
    p.set_defaults(handler="pure_jax.world.course:main")


def _add_step_response(sub):
    p = sub.add_parser("step-response", help="velocity step response of the balancing robot",
                       description="The robot, balancing with no rider input, commanded a forward velocity step.")
    p.add_argument("--backend", choices=("reduced", "mjx"), default="reduced", help="physics backend (default reduced)")
    p.add_argument("--speed", type=float, default=0.5, help="step size, m/s forward (default 0.5)")
    p.add_argument("--seconds", type=float, default=3.0, help="duration, s (default 3)")
    p.add_argument("--json", required=True, help="output JSON: t, v, tilt sampled at the control rate")
    p.add_argument("--plot", help="also draw the response of both backends to this PNG")
    p.set_defaults(handler="pure_jax.dynamics.step_response:main")


def add_calibration_args(p, randomise=False):
    """``--calibration FILE`` (and ``--randomise-calibration``) on a parser; the caller passes them to
    :func:`pure_jax.rider.calibration.use` (the CLI does it before every handler)."""
    p.add_argument("--calibration", metavar="FILE", help="rider model calibration (YAML from pure-jax calibrate; "
                   "default: the one shipped in the package)")
    if randomise:
        p.add_argument("--randomise-calibration", action="store_true", help="each rider draws the calibration's "
                       "fitted constants from its covariance (robust to what the study leaves loose)")


def _add_riders_args(p):
    p.add_argument("--group", choices=("abu", "mwcu", "all"), default="all", help="user group to sample riders from (default all)")
    p.add_argument("--riders", type=int, default=10, help="number of sampled riders (default 10)")
    p.add_argument("--riders-file", help="rider CSV (formats.md) instead of sampled riders")


def _add_evaluate(sub):
    p = sub.add_parser("evaluate", help="simulated trials with and without shared control",
                       description="Simulated trials of riders on courses, with and without shared control; "
                                   "JSON with the means per trial of Ci, Tc, Ct, Cm, failures, completed, per course.")
    p.add_argument("--params", help="parameter YAML (default: the node's defaults)")
    p.add_argument("--compare", nargs=2, metavar=("A.yaml", "B.yaml"),
                   help="score two parameter files on the same riders, courses and noise (and no shared control "
                        "beside them); the JSON gives B's paired change against A with 95 %% intervals")
    p.add_argument("--trials-csv", metavar="OUT.csv", help="also write one row per trial (rider, group, course, "
                   "trial, mode, params, Ci, Ct, Cm, Tc, completed, failure, fell, diverged, intrusiveness)")
    p.add_argument("--course", action="append", default=[], help="course YAML or built-in name (repeatable; default: the study's four)")
    _add_riders_args(p)
    p.add_argument("--trials", type=int, default=3, help="trials per rider and course (default 3)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--backend", choices=("reduced", "mjx"), default="reduced", help="physics backend (default reduced)")
    p.add_argument("--json", required=True, help="output JSON")
    add_calibration_args(p, randomise=True)
    p.set_defaults(handler="optimise.evaluate:main")


def _add_study(sub):
    p = sub.add_parser("study", help="the simulated counterpart of the published study",
                       description="10 sampled riders per group, 2 courses x 2 widths x 2 modes x 3 trials each; "
                                   "prints Table II and writes study.json, trials.csv and figures.")
    p.add_argument("--params", help="parameter YAML (default: the node's defaults)")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--seeds", metavar="LIST", help="the protocol on several independent populations in one batch, "
                   "e.g. 0-19: in how many each finding holds, each cell's mean and spread over populations "
                   "(writes seeds.json and seeds_cells.png)")
    p.add_argument("--riders", type=int, default=10, help="riders per group (default 10, as the study)")
    p.add_argument("--backend", choices=("reduced", "mjx"), default="reduced", help="physics backend (default reduced)")
    add_calibration_args(p)
    p.set_defaults(handler="optimise.study:main")


def _add_calibrate(sub):
    p = sub.add_parser("calibrate", help="fit the rider model's population constants to the published study",
                       description="Fits the rider model's population constants to the paper's Table II and text "
                                   "findings (simulated over several populations), with their covariance, "
                                   "identifiability and a leave-one-course-out check; writes CALIB.yaml (loadable "
                                   "with --calibration) and CALIB_cells.png.")
    p.add_argument("--out", required=True, help="output calibration YAML")
    p.add_argument("--fit", nargs="+", metavar="NAME", help="constants to fit (default: every constant but torso_wn, "
                   "torso_wn_min and yaw_gain; names: pure_jax/rider/calibration.py)")
    p.add_argument("--quick", action="store_true", help="three constants, one population, one iteration, no "
                   "leave-one-course-out (a smoke test, about 2 minutes)")
    p.add_argument("--populations", type=int, help="populations of 20 riders the simulated cells average over")
    p.add_argument("--iterations", type=int, help="Levenberg-Marquardt iterations (default 3)")
    p.add_argument("--loco-iterations", type=int, help="iterations of each leave-one-course-out fit, from the centre "
                   "of every range or on from the starting calibration's own such fits (default 2; 0: no "
                   "leave-one-course-out; --quick: 0)")
    p.add_argument("--target", help="fit to this table instead of the paper's (YAML: stat -> column -> [mean, se])")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_calibration_args(p)
    p.set_defaults(handler="optimise.calibrate:main")


def _add_tune(sub):
    p = sub.add_parser("tune", help="tune the shared controller per user group or per rider",
                       description="Tunes the controller's parameters on simulated training trials, chooses what to "
                                   "export on validation trials, and reports it against the node's defaults on test "
                                   "trials (disjoint riders, courses and noise; paired, with 95 %% intervals). Writes "
                                   "DIR/G.yaml (loadable by the node), DIR/G.json (provenance), DIR/G_report.md and "
                                   "figures.")
    p.add_argument("--group", choices=("abu", "mwcu", "all"), default="all", help="user group (default all)")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--method", choices=("grad", "es", "both"), default="both",
                   help="gradient (optax, smooth loop), evolution strategy (evosax CMA-ES, exact loop), or both "
                        "(default); validation chooses what is exported")
    p.add_argument("--params", nargs="+", metavar="NAME", help="which live parameters to tune (default eta zeta epsilon FB_coef LR_coef)")
    p.add_argument("--fix", nargs="+", metavar="NAME=VALUE", help="hold live parameters at these values (within the "
                   "node's ranges), e.g. --fix max_speed=0.8 zeta=1.0; a fixed name is not tuned, and every trial "
                   "(the defaults' and no shared control's too) runs with it")
    p.add_argument("--bounds", nargs="+", metavar="NAME=LO:HI", help="narrow a tuned parameter's range (inside the "
                   "node's), e.g. --bounds eta=3:7")
    p.add_argument("--steps", type=int, help="optimiser steps (default depends on --quick and --budget)")
    p.add_argument("--budget", type=float, metavar="MINUTES", help="scale the job's sizes (steps, validation and test "
                   "trials) to about this wall time on 2 CPU cores (default 10)")
    p.add_argument("--quick", action="store_true", help="a small, fast run (a smoke test: its figures mean little)")
    p.add_argument("--riders-file", help="rider CSV (formats.md); its riders are split into training, validation and "
                   "test folds")
    p.add_argument("--per-rider", action="store_true", help="with --riders-file: one parameter file per rider id "
                   "(that rider's test trials are on test courses with noise never used in training)")
    p.add_argument("--risk", choices=("mean", "cvar"), default="mean", help="what is minimised over riders: the mean "
                   "objective (default), or cvar: the mean over the worst 20 %% of riders of each rider's mean "
                   "objective (risk-averse; validation chooses by the same)")
    p.add_argument("--pareto", type=int, default=0, metavar="K", help="also K CMA-ES runs along the Ci / Tc trade-off "
                   "(time weight from 1/4 to 4x the group's), the front drawn from validation figures: writes "
                   "G_pareto_I.yaml for each front file (test figures in G_report.md) and G_pareto.png")
    p.add_argument("--check-mjx", type=int, default=0, metavar="N", help="also run N test trials of the defaults and "
                   "the exported file on the MJX backend and report them beside the reduced model's")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--resume", action="store_true", help="resume from the checkpoint in --out")
    p.add_argument("--weights", metavar="NAME=V,...",
                   help="objective weights over the group's defaults, e.g. time=3,ci=2 (names: ci time intrusion "
                        "oscillation effort ci_per_penetration; optimise/objective.py)")
    add_calibration_args(p, randomise=True)
    p.set_defaults(handler="optimise.tune:main")


def _add_objective(sub):
    p = sub.add_parser("objective", help="the tuner's own objective (and its gradient) at parameter files",
                       description="Evaluates the objective pure-jax tune optimises, on the tuner's own trials, "
                                   "horizon, precision and weights, at each parameter file (one batch); with --grad "
                                   "its gradient with respect to each tuned parameter, in the node's units.")
    p.add_argument("--group", choices=("abu", "mwcu", "all"), default="all", help="user group (default all)")
    p.add_argument("--params", nargs="+", required=True, metavar="P.yaml", help="parameter files (missing names: defaults)")
    p.add_argument("--temperature", type=float, default=0.0, help="0 (default): the exact objective (CMA-ES's); > 0: "
                   "the smooth objective at that temperature (the gradient method's: 0.05 -> 0.005)")
    p.add_argument("--grad", action="store_true", help="also the gradient (needs --temperature > 0)")
    p.add_argument("--reverse", action="store_true", help="with --grad: by reverse mode instead of forward mode")
    p.add_argument("--batch", choices=("train", "validation"), default="train",
                   help="the tuner's first training batch (default) or its validation set (exact objective only)")
    p.add_argument("--quick", action="store_true", help="the sizes of pure-jax tune --quick")
    p.add_argument("--weights", metavar="NAME=V,...", help="objective weights over the group's defaults")
    p.add_argument("--seed", type=int, default=0, help="the tuning job's seed (default 0)")
    p.add_argument("--json", required=True, help="output JSON: values, grad, temperature, trials, nonfinite")
    add_calibration_args(p, randomise=False)
    p.set_defaults(handler="optimise.tune:objective_main")


def _add_bench(sub):
    p = sub.add_parser("bench", help="throughput figures, measured in one run",
                       description="Closed-loop throughput per backend, native MuJoCo physics, gradient cost ratio, "
                                   "sharding, and the default tuning job's wall time and peak memory.")
    p.add_argument("--json", required=True, help="output JSON")
    p.add_argument("--batch", type=int, default=1024, help="batch of riders x courses (default 1024)")
    p.add_argument("--seconds", type=float, default=2.0, help="simulated seconds per rollout (default 2)")
    p.add_argument("--skip-mjx", action="store_true", help="leave out the MJX backend")
    p.add_argument("--skip-tune-job", action="store_true",
                   help="leave out the default tuning job (pure-jax tune --group all, 5 to 10 minutes on 2 cores)")
    p.set_defaults(handler="pure_jax.bench.run:main")


def default_cpu_devices() -> int:
    """One JAX CPU device per core this process may run on (at most 16). On 2 cores two
    devices run the closed loop about 1.5x faster than one (``pure-jax bench``, sharding):
    one device's fused loops are split over the cores by XLA, which scales poorly at this
    loop's small per-tick work. (The flag only shapes the CPU platform; a GPU stays the
    default device where there is one.)"""
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    return max(1, min(cores, 16))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pure-jax", description="Simulate and tune PURE's shared controller.")
    from pure_jax import __version__
    parser.add_argument("--version", action="version", version=f"pure-jax {__version__}")
    scale = parser.add_argument_group("scale-out (any command)")
    scale.add_argument("--cpu-devices", type=int, metavar="N",
                       help="split the CPU into N JAX devices, the batch sharded over them (default: one per "
                            "core, at most 16; 1: one device; README, Throughput, has the measured gain)")
    scale.add_argument("--coordinator", metavar="HOST:PORT", help="jax.distributed coordinator address (multi-host runs)")
    scale.add_argument("--num-processes", type=int, default=1, help="number of processes in a multi-host run")
    scale.add_argument("--process-id", type=int, default=0, help="this process's id in a multi-host run")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for add in (_add_tune, _add_calibrate, _add_objective, _add_evaluate, _add_study, _add_replay, _add_scan, _add_courses, _add_step_response, _add_bench):
        add(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "2")
    from pure_jax.errors import InputError

    if args.cpu_devices is None and "xla_force_host_platform_device_count" not in os.environ.get("XLA_FLAGS", ""):
        args.cpu_devices = default_cpu_devices()
    if args.cpu_devices is not None:
        if args.cpu_devices < 1:
            print("pure-jax: error: --cpu-devices: must be at least 1", file=sys.stderr)
            return 2
        # Must precede JAX's first use; commands import JAX only below.
        os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "")
                                   + f" --xla_force_host_platform_device_count={args.cpu_devices}").strip()
    if args.coordinator:
        if not 0 <= args.process_id < args.num_processes:
            print("pure-jax: error: --process-id: must be in [0, --num-processes)", file=sys.stderr)
            return 2
        from pure_jax import shard
        shard.initialize(args.coordinator, args.num_processes, args.process_id)

    module_name, func_name = args.handler.split(":")
    try:
        if hasattr(args, "calibration"):
            from pure_jax.rider import calibration
            calibration.use(args.calibration, getattr(args, "randomise_calibration", False))
        handler = getattr(importlib.import_module(module_name), func_name)
        return int(handler(args) or 0)
    except InputError as e:
        print(f"pure-jax: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("pure-jax: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
