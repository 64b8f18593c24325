"""Terrains as Drake collision geometry: flat ground, uniform slopes and compound courses.

Every terrain is a piecewise-linear profile in the sagittal (x-z) plane, extruded along y.
The course starts at x = 0, z = 0 (where the robot is placed) and is described by stretches
``(length_m, angle_deg)``: ``length_m`` is measured along the ground and ``angle_deg`` is
positive uphill. Ground behind the start continues the first stretch; ground past the last
stretch continues it for ``TAIL_M`` metres. A single stretch (flat ground, a uniform slope)
is an infinite ``HalfSpace``; a compound course is a chain of boxes.

Distance walked is measured along the course: :meth:`Terrain.distance_along` maps a forward
position x to the arc length of the profile from the start.
"""

from __future__ import annotations

import dataclasses
import logging
import math

import numpy as np
from pydrake.geometry import Box, HalfSpace
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant

TERRAIN_KINDS = ("flat", "slope", "compound")



class _NoDeformableHalfSpaceWarning(logging.Filter):
    """Drops Drake's warning that half spaces take no part in deformable contact: this
    project has no deformable bodies, and the warning would repeat on every build."""

    def filter(self, record):
        return "half spaces are not currently supported for deformable" not in record.getMessage()


logging.getLogger("drake").addFilter(_NoDeformableHalfSpaceWarning())

LEAD_M = 5.0  # m, ground behind the start, continuing the first stretch
TAIL_M = 200.0  # m, ground past the last stretch, continuing it
BOX_THICKNESS_M = 1.0  # m, depth of the boxes of a compound course
WIDTH_M = 4.0  # m, lateral extent of the boxes of a compound course


@dataclasses.dataclass(kw_only=True)
class TerrainConfig:
    """A terrain as typed config (``yaml_load_typed``)."""

    kind: str = "flat"  # one of TERRAIN_KINDS
    slope_deg: float = 0.0  # deg, [-30, 30], uphill positive; used by kind "slope"
    # Stretches of kind "compound": (length along the ground in m, angle in deg).
    # The default (downhill, flat, uphill) is longer than a 30-s walk at 0.5 m/s.
    segments: list[tuple[float, float]] = dataclasses.field(
        default_factory=lambda: [(6.0, -5.0), (6.0, 0.0), (12.0, 5.0)])
    friction: float = 1.0  # Coulomb friction coefficient, (0, 3]


def slope_terrain(slope_deg: float) -> TerrainConfig:
    """A uniform slope of ``slope_deg`` (deg, uphill +); flat ground for 0."""
    if slope_deg == 0:
        return TerrainConfig(kind="flat")
    return TerrainConfig(kind="slope", slope_deg=slope_deg)


class Terrain:
    """A piecewise-linear ground profile.

    Args:
      segments: stretches ``(length_m, angle_deg)``; lengths > 0, |angle| < 45 deg.
      friction: Coulomb friction coefficient (static = dynamic), > 0.
    """

    def __init__(self, *, segments, friction: float = 1.0, name: str = "terrain"):
        segments = [(float(length), float(angle)) for length, angle in segments]
        if not segments:
            raise ValueError("a terrain needs at least one stretch")
        for length, angle in segments:
            if not length > 0:
                raise ValueError(f"terrain stretch length must be > 0 m, got {length}")
            if not abs(angle) < 45:
                raise ValueError(f"terrain angle must be within (-45, 45) deg, got {angle}")
        if not friction > 0:
            raise ValueError(f"terrain friction must be > 0, got {friction}")
        self.name = name
        self.friction = float(friction)
        self.segments = segments
        angles = np.radians([angle for _, angle in segments])
        lengths = np.array([length for length, _ in segments])
        # Break points of the profile: x and z at the start of each stretch, and the end.
        dx = lengths * np.cos(angles)
        dz = lengths * np.sin(angles)
        self._x = np.concatenate([[0.0], np.cumsum(dx)])
        self._z = np.concatenate([[0.0], np.cumsum(dz)])
        self._s = np.concatenate([[0.0], np.cumsum(lengths)])
        self._angles = angles

    @classmethod
    def from_config(cls, config: TerrainConfig) -> "Terrain":
        if config.kind == "flat":
            return cls(segments=[(1.0, 0.0)], friction=config.friction, name="flat")
        if config.kind == "slope":
            return cls(segments=[(1.0, config.slope_deg)], friction=config.friction,
                       name=f"slope {config.slope_deg:+g} deg")
        if config.kind == "compound":
            return cls(segments=config.segments, friction=config.friction, name="compound")
        raise ValueError(
            f"unknown terrain {config.kind!r}; choose one of {', '.join(TERRAIN_KINDS)}")

    @property
    def is_uniform(self) -> bool:
        return len(set(self._angles)) == 1

    def _stretch(self, x):
        """Index of the stretch under x (the first / last stretch extend outwards)."""
        return np.clip(np.searchsorted(self._x, x, side="right") - 1, 0, len(self._angles) - 1)

    def slope_at(self, x) -> np.ndarray | float:
        """Ground angle (rad, uphill positive) under forward position x (m)."""
        return self._angles[self._stretch(x)]

    def height(self, x) -> np.ndarray | float:
        """Ground height (m) at forward position x (m)."""
        i = self._stretch(x)
        return self._z[i] + (np.asarray(x) - self._x[i]) * np.tan(self._angles[i])

    def distance_along(self, x) -> np.ndarray | float:
        """Arc length of the course (m) from the start (x = 0) to forward position x."""
        i = self._stretch(x)
        return self._s[i] + (np.asarray(x) - self._x[i]) / np.cos(self._angles[i])

    def add_to_plant(self, plant: MultibodyPlant, properties=None) -> None:
        """Registers the ground's collision and visual geometry on the world body, its
        contact with ``properties`` (Drake ``ProximityProperties``; default: this terrain's
        friction and Drake's defaults for the rest)."""
        friction = properties or CoulombFriction(self.friction, self.friction)
        world = plant.world_body()
        if self.is_uniform:
            pose = RigidTransform(RotationMatrix.MakeYRotation(-self._angles[0]))
            plant.RegisterCollisionGeometry(world, pose, HalfSpace(), "ground", friction)
            plant.RegisterVisualGeometry(world, pose, HalfSpace(), "ground_visual",
                                         [0.55, 0.6, 0.5, 1.0])
            return
        x = np.concatenate([[-LEAD_M * math.cos(self._angles[0])], self._x[1:-1],
                            [self._x[-1] + TAIL_M * math.cos(self._angles[-1])]])
        z = [self.height(xi) for xi in x]
        for i in range(len(self._angles)):
            angle = self._angles[i]
            length = math.hypot(x[i + 1] - x[i], z[i + 1] - z[i])
            # Box top face centre lies on the profile's midpoint of this stretch.
            rotation = RotationMatrix.MakeYRotation(-angle)
            mid = np.array([(x[i] + x[i + 1]) / 2, 0.0, (z[i] + z[i + 1]) / 2])
            centre = mid - rotation.multiply([0.0, 0.0, BOX_THICKNESS_M / 2])
            # Overlap neighbouring boxes a little so no gap opens at a convex joint.
            box = Box(length + 0.02, WIDTH_M, BOX_THICKNESS_M)
            pose = RigidTransform(rotation, centre)
            plant.RegisterCollisionGeometry(world, pose, box, f"ground_{i}", friction)
            shade = 0.5 + 0.1 * (i % 2)
            plant.RegisterVisualGeometry(world, pose, box, f"ground_visual_{i}",
                                         [shade, 0.6, 0.5, 1.0])
