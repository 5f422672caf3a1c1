"""Spatial kinematics in one namespace: rotations, transforms, lines, screws, twists, wrenches.

This module gathers :mod:`mechmanip.rotation` (Mason 2001, section 3.1-3.2:
rotation matrices, quaternions, ZYZ Euler angles, homogeneous transforms) and
:mod:`mechmanip.screws` (section 3.2-3.3: Plücker lines, screws, twists,
wrenches, Chasles and Poinsot, contact screws and first-order constraint), and
:mod:`mechmanip.se3` (exponential coordinates, adjoints, interpolation,
projection onto SO(3) and SE(3)). Every conversion, product and transform
takes one item or a stack (``(..., 3, 3)``, ``(..., 4, 4)``, ``(..., 4)``,
``(..., 6)``) and checks the whole array once.
Planar twists and wrenches are in :mod:`mechmanip.planar`
(``mechmanip.spatial.PlanarTwist`` and ``PlanarWrench`` are deprecated aliases).

Examples
--------
>>> import numpy as np
>>> from mechmanip import spatial
>>> q = spatial.quaternion_from_rotation(spatial.rotation_from_axis_angle([0, 0, 1], np.pi))
>>> np.round(q, 12)
array([0., 0., 0., 1.])
"""

from __future__ import annotations

from mechmanip._deprecation import module_getattr
from mechmanip.rotation import (
    axis_angle_from_quaternion,
    axis_angle_from_rotation,
    compose_transforms,
    cross_matrix,
    differential_rotation,
    euler_zyz_from_rotation,
    invert_transform,
    quaternion_angle,
    quaternion_conjugate,
    quaternion_distance,
    quaternion_from_axis_angle,
    quaternion_from_rotation,
    quaternion_inverse,
    quaternion_multiply,
    quaternion_rotate,
    random_quaternions,
    random_rotations,
    rotation_angle,
    rotation_from_axis_angle,
    rotation_from_euler_zyz,
    rotation_from_quaternion,
    slerp,
    transform,
    transform_parts,
    transform_point,
    uncross_matrix,
)
from mechmanip.screws import (
    Line,
    PoinsotReduction,
    Reciprocity,
    ScrewMotion,
    Twist,
    Wrench,
    classify_reciprocity,
    contact_screw,
    line_angle,
    line_distance,
    line_moment,
    line_through,
    lines_intersect,
    poinsot_reduction,
    reciprocal_product,
    reciprocal_twists,
    screw_axis,
    screw_from_displacement,
    screw_from_line,
    screw_pitch,
    twist_is_feasible,
)
from mechmanip.se3 import (
    ad,
    adjoint,
    pose_from_transform,
    project_to_se3,
    project_to_so3,
    rotation_from_rotation_vector,
    rotation_vector_from_rotation,
    screw_interpolation,
    transform_from_pose,
    transform_from_twist,
    transform_twists,
    transform_wrenches,
    twist_from_transform,
    twist_hat,
    twist_vee,
)

__all__ = [
    "Line",
    "PoinsotReduction",
    "Reciprocity",
    "ScrewMotion",
    "Twist",
    "Wrench",
    "ad",
    "adjoint",
    "axis_angle_from_quaternion",
    "axis_angle_from_rotation",
    "classify_reciprocity",
    "compose_transforms",
    "contact_screw",
    "cross_matrix",
    "differential_rotation",
    "euler_zyz_from_rotation",
    "invert_transform",
    "line_angle",
    "line_distance",
    "line_moment",
    "line_through",
    "lines_intersect",
    "poinsot_reduction",
    "pose_from_transform",
    "project_to_se3",
    "project_to_so3",
    "quaternion_angle",
    "quaternion_conjugate",
    "quaternion_distance",
    "quaternion_from_axis_angle",
    "quaternion_from_rotation",
    "quaternion_inverse",
    "quaternion_multiply",
    "quaternion_rotate",
    "random_quaternions",
    "random_rotations",
    "reciprocal_product",
    "reciprocal_twists",
    "rotation_angle",
    "rotation_from_axis_angle",
    "rotation_from_euler_zyz",
    "rotation_from_quaternion",
    "rotation_from_rotation_vector",
    "rotation_vector_from_rotation",
    "screw_axis",
    "screw_from_displacement",
    "screw_from_line",
    "screw_interpolation",
    "screw_pitch",
    "slerp",
    "transform",
    "transform_from_pose",
    "transform_from_twist",
    "transform_parts",
    "transform_point",
    "transform_twists",
    "transform_wrenches",
    "twist_from_transform",
    "twist_hat",
    "twist_is_feasible",
    "twist_vee",
    "uncross_matrix",
]

#: Planar twists and wrenches moved to mechmanip.planar (deprecated aliases, one release).
__getattr__ = module_getattr(
    "mechmanip.spatial",
    {
        "PlanarTwist": ("mechmanip.planar_twists", "PlanarTwist"),
        "PlanarWrench": ("mechmanip.planar_twists", "PlanarWrench"),
    },
)
