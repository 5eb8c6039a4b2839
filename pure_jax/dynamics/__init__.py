"""Ballbot physics."""
