"""Riders: profiles and populations, behaviour, the lean-to-command mapping."""
from pure_jax.rider.profile import (
    GROUPS, PAYLOAD_LIMIT_KG, TABLE_I, CSV_COLUMNS, RiderProfile, TesRanges,
    derive_traits, load_riders_csv, rider_body, sample_population, tes_ranges,
    torso_inertia, trunk_capacity, TrunkModel, trunk_model,
)
from pure_jax.rider.mapping import lean_to_command
from pure_jax.rider.behaviour import Plan, RiderAction, RiderState, act, full_lean, init_rider, plan, tick

__all__ = [
    "GROUPS", "PAYLOAD_LIMIT_KG", "TABLE_I", "CSV_COLUMNS", "RiderProfile", "TesRanges",
    "derive_traits", "load_riders_csv", "rider_body", "sample_population", "tes_ranges",
    "torso_inertia", "trunk_capacity", "TrunkModel", "trunk_model", "lean_to_command", "RiderAction", "RiderState",
    "act", "full_lean", "init_rider", "Plan", "plan", "tick",
]
