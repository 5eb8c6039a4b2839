"""pure-jax: a differentiable simulator and tuner for PURE's shared controller."""
__version__ = "0.1.0"
