"""Ballbot physics: the PURE robot with a seated rider, two backends behind one contract.

``reduced_backend()`` (pure JAX planar model, the workhorse) and ``mjx_backend()`` (MuJoCo MJX
on ``MJCF_PATH``, the reference physics) share the LQR-PI low-level controller
(:mod:`pure_jax.dynamics.lqr`), whose gains come from the model's linearisation. See
docs/ARCHITECTURE.md for the contract.
"""
from pure_jax.dynamics.api import Backend, Command, Observation, command  # noqa: F401
from pure_jax.dynamics.robot import MJCF_PATH, RiderBody, make_rider, nominal_rider  # noqa: F401
from pure_jax.dynamics.reduced import reduced_backend  # noqa: F401

# (the submodule mjx_backend is shadowed by its function here: reach the module itself with
#  importlib.import_module("pure_jax.dynamics.mjx_backend"); MJX itself is imported lazily)
from pure_jax.dynamics.mjx_backend import mjx_backend  # noqa: F401,E402
