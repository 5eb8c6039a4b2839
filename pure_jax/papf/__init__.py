"""The onboard shared controller (onboard.md) in pure JAX, and the replay of controller logs."""
from pure_jax.papf.controller import (
    ControllerState,
    ScanFeatures,
    Support,
    TickOutput,
    influence_radius,
    init_state,
    prepare_scan,
    strip_split,
    support,
    tick,
    tick_prepared,
)
from pure_jax.papf.replay import load_log, replay

__all__ = [
    "ControllerState",
    "ScanFeatures",
    "Support",
    "TickOutput",
    "influence_radius",
    "init_state",
    "prepare_scan",
    "strip_split",
    "support",
    "tick",
    "tick_prepared",
    "load_log",
    "replay",
]
