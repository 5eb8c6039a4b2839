"""Courses (walls of cardboard boxes), the simulated obstacle scan, contact and collision accounting.

Submodules: ``course`` (CourseSpec, Course, load_course, to_course, stack_courses,
generate_course, BUILTIN_COURSES, STUDY_COURSES), ``scan`` (MAX_RANGE, beam_angles, scan,
add_noise), ``collisions`` (ROBOT_RADIUS, CollisionState, init_collisions, contact,
update_collisions, counts, ci, crossed_finish, soft_penetration), ``build_courses`` (how the
courses are made). Names are importable from here too (loaded on first use, so importing the
package stays cheap).
"""
from __future__ import annotations

import importlib

_EXPORTS = {
    "course": ("CourseSpec", "Course", "load_course", "parse_course", "to_course", "stack_courses", "generate_course",
               "BUILTIN_COURSES", "STUDY_COURSES", "route_clearance", "check_course"),
    "scan": ("MAX_RANGE", "beam_angles", "add_noise"),  # the function scan: pure_jax.world.scan.scan
    "collisions": ("ROBOT_RADIUS", "CollisionState", "init_collisions", "contact", "update_collisions", "counts", "ci",
                   "crossed_finish", "soft_penetration", "box_distance"),
}
_WHERE = {name: mod for mod, names in _EXPORTS.items() for name in names}
__all__ = sorted(_WHERE)


def __getattr__(name):
    if name in _WHERE:
        return getattr(importlib.import_module(f"{__name__}.{_WHERE[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
