"""sharplines: the closed sharp feature lines of a point cloud (Demarsin et al., CAD 39, 2007).

    import numpy as np, sharplines
    points = sharplines.read_points("part.ply")          # (N, 3) float64
    r = sharplines.detect(points)                        # the paper's defaults
    for curve, kind, closed in zip(r.lines, r.lines.kinds, r.lines.closed):
        ...                                              # curve: (M, 3) array
    r.report["lines"]["cycles"], r.cluster, r.normals    # what the run measured, per point

Keyword parameters of detect are the command line's options without their "--", dashes as
underscores (--noise-threshold 0.1 is noise_threshold=0.1), with the same defaults and checks;
sharplines.parameters() lists them. Bad input raises ValueError with the command line's message.
The run releases the GIL; Ctrl-C stops it (KeyboardInterrupt).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Callable, Iterator, Optional, Union

import numpy as np

from . import _sharplines
from ._sharplines import Cancelled

__all__ = ["detect", "Detection", "Lines", "Shape", "Scan", "read_points", "read_lines", "generate", "sample", "scan",
           "evaluate", "parameters", "Cancelled"]

KINDS = ("sharp", "border", "ambiguous")
CONVEXITY = ("unknown", "convex", "concave")


class Lines:
    """A set of polylines over shared vertices, as the line files hold them.

    positions: (V, 3) float64; curve i runs through positions[vertices[offsets[i]:offsets[i + 1]]];
    kinds[i]: "sharp", "border" or "ambiguous" (ground truth only); closed[i]: the last vertex
    joins the first (which is not repeated). len(lines) is the number of curves; lines[i] and
    iteration give each curve as an (M, 3) array. spacing: s of the cloud (ground truth), else 0.

    What the faces beside each curve are (detect fills these when the localisation runs; None
    when not known): faces (C, 2) int64, the two clusters (Detection.cluster ids) it separates,
    -1 unknown (a border curve has one); dihedral (C,) float64, their mean angle in degrees (90
    at a cube's edge, 180 flat; NaN unknown); convexity[i]: "convex", "concave" or "unknown";
    side_normals (V, 6) float64: at each position the outward unit normals of its curve's two
    faces (zeros at junctions and where unknown).
    """

    def __init__(self, positions, vertices, offsets, kinds, closed, spacing=0.0,
                 faces=None, dihedral=None, convexity=None, side_normals=None):
        self.positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
        self.vertices = np.asarray(vertices, dtype=np.int64)
        self.offsets = np.asarray(offsets, dtype=np.int64)
        self.kinds = [KINDS[k] if not isinstance(k, str) else k for k in kinds]
        self.closed = np.asarray(closed, dtype=bool)
        self.spacing = float(spacing)
        self.faces = None if faces is None else np.asarray(faces, dtype=np.int64).reshape(-1, 2)
        self.dihedral = None if dihedral is None else np.asarray(dihedral, dtype=np.float64)
        self.convexity = None if convexity is None else [
            CONVEXITY[k] if not isinstance(k, str) else k for k in convexity]
        self.side_normals = None if side_normals is None else np.asarray(side_normals, dtype=np.float64).reshape(-1, 6)

    @classmethod
    def _from(cls, d: dict) -> "Lines":
        return cls(d["positions"], d["vertices"], d["offsets"], d["kinds"], d["closed"], d["spacing"],
                   d.get("faces"), d.get("dihedral"), d.get("convexity"), d.get("side_normals"))

    def _to(self) -> dict:
        d = {"positions": self.positions, "vertices": self.vertices, "offsets": self.offsets,
             "kinds": np.array([KINDS.index(k) for k in self.kinds], dtype=np.int64),
             "closed": self.closed, "spacing": self.spacing}
        if self.faces is not None:
            d["faces"] = self.faces
            d["dihedral"] = self.dihedral
            d["convexity"] = np.array([CONVEXITY.index(k) for k in self.convexity], dtype=np.int64)
        if self.side_normals is not None:
            d["side_normals"] = self.side_normals
        return d

    def __len__(self) -> int:
        return len(self.offsets) - 1

    def __getitem__(self, i: int) -> np.ndarray:
        if not -len(self) <= i < len(self):
            raise IndexError(f"curve {i} of {len(self)}")
        i %= len(self)
        return self.positions[self.vertices[self.offsets[i]:self.offsets[i + 1]]]

    def __iter__(self) -> Iterator[np.ndarray]:
        return (self[i] for i in range(len(self)))

    def of_kind(self, kind: str) -> list:
        """The curves of one kind ("sharp", "border"), as (M, 3) arrays."""
        return [self[i] for i in range(len(self)) if self.kinds[i] == kind]

    def length(self) -> float:
        """Total length, closing segments included."""
        total = 0.0
        for i, c in enumerate(self):
            if self.closed[i] and len(c) >= 3:
                c = np.vstack([c, c[:1]])
            total += float(np.linalg.norm(np.diff(c, axis=0), axis=1).sum())
        return total

    def write(self, path: Union[str, os.PathLike], precision: str = "auto") -> None:
        """Writes a line file (.obj, .ply or .vtp), as detect -o does (all or nothing)."""
        _sharplines.write_lines(os.fspath(path), self._to(), precision)

    def __repr__(self) -> str:
        return f"Lines({len(self)} curves, {len(self.positions)} vertices)"


@dataclass
class Detection:
    """What detect found: the lines, per point of the input (in its order) the normal
    (unit, unoriented, float32), the cluster (0 .. clusters - 1) and its size, the border and
    outlier flags, the first point with the same coordinates; the report as a dict (the
    JSON of detect --report); and stages, the graphs of the method's steps 2-7 by name (G_all,
    G_extended, G_pruned_mst, G_pruned_branches, G_closed, G_smooth), each a dict of positions
    (V, 3), edges (E, 2) index pairs, size (the cluster's points; 0 for added vertices) and
    large (V,) bool."""
    lines: Lines
    normals: np.ndarray
    variation: np.ndarray
    cluster: np.ndarray
    cluster_size: np.ndarray
    border: np.ndarray
    outlier: np.ndarray
    first_copy: np.ndarray
    report: dict
    stages: dict = None

    @property
    def curves(self) -> list:
        """Every curve as an (M, 3) array."""
        return list(self.lines)

    def __repr__(self) -> str:
        n = self.report["lines"]
        return (f"Detection({n['curves']} curves, {n['cycles']} cycles, {n['endpoints']} endpoints, "
                f"{len(self.cluster)} points)")


@dataclass
class Shape:
    """A test cloud with its exact ground truth: points (N, 3), ground_truth (Lines), spacing s
    (mean nearest-neighbour distance of the clean points); normals (exact, generate only)."""
    points: np.ndarray
    ground_truth: Lines
    spacing: float
    normals: Optional[np.ndarray] = None


def detect(points, *, progress: Optional[Callable[[str, int, int], bool]] = None,
           config: Union[None, dict, str, os.PathLike] = None, name: str = "points", force: bool = False,
           **parameters) -> Detection:
    """The closed feature lines of a point cloud.

    points: (N, 3) array-like of x, y, z (float32, float64, any real dtype).
    parameters: keyword arguments named as the command line's options (sharplines.parameters()).
    config: a dict of parameters nested as a report's "parameters" ({"prune": {"d_max": 6}}), a
      whole report, or the path of such a JSON file (detect --config); keywords win over it.
    progress: called as progress(stage, done, total) now and then on this thread; return False
      to stop the run (raises sharplines.Cancelled); None (no return value) goes on.
    name: what error messages call the input.
    force: run even when the memory estimate exceeds the available memory (detect --force).
    Raises ValueError for bad input (too few points, NaN, a parameter out of range), TypeError
    for an unknown keyword or a value of the wrong type, MemoryError when the run's estimated
    peak does not fit in the memory available (the command line's check and message).
    """
    config_text, config_name = None, ""
    if isinstance(config, dict):
        config_text, config_name = json.dumps(config), "config"
    elif config is not None:
        config_name = os.fspath(config)
        try:
            with open(config_name, encoding="utf-8") as f:
                config_text = f.read()
        except OSError as e:
            raise ValueError(f"{config_name}: cannot read the parameter file ({e.strerror})") from None
    out = _sharplines.detect(points, parameters, config_text, config_name, progress, name, bool(force))
    report = json.loads(out.pop("report"))
    return Detection(lines=Lines._from(out.pop("lines")), report=report, **out)


def parameters() -> list:
    """Every keyword parameter of detect: name, default, type, rule, help, and its key in the
    report's "parameters" ("stage.field")."""
    return _sharplines.parameters()


def read_points(path: Union[str, os.PathLike], format: str = "", strict: bool = False) -> np.ndarray:
    """The points of a cloud file (PLY, XYZ/TXT/CSV/PTS, PCD, OBJ, LAS, OFF, STL) as (N, 3)
    float64. NaN rows are dropped unless strict. Raises ValueError naming the file."""
    return _sharplines.read_points(os.fspath(path), format, strict)


def read_lines(path: Union[str, os.PathLike]) -> Lines:
    """A line file (.obj or .ply, as detect writes them, or MeshLab/CloudCompare/Blender's)."""
    return Lines._from(_sharplines.read_lines(os.fspath(path)))


def generate(shape: str, points: int = 0, noise: float = 0.0, seed: int = 1, sampling: str = "uniform",
             equal_radii: bool = False) -> Shape:
    """One of the analytic test shapes (cube, cylinders, brick, lblock, opencube, cone, plane,
    sphere) sampled with exact ground truth, as `sharplines generate` does. noise: Gaussian
    sigma along the normal, in s; points 0: the shape's default count."""
    d = _sharplines.generate(shape, points, noise, seed, sampling, equal_radii)
    return Shape(d["points"], Lines._from(d["ground_truth"]), d["spacing"], d["normals"])


def sample(mesh: Union[str, os.PathLike], points: int = 50_000, noise: float = 0.0, seed: int = 1,
           sampling: str = "uniform", sharp_angle: float = 30.0, ambiguous_angle: float = 10.0) -> Shape:
    """A triangle mesh (OBJ, PLY, STL, OFF) sampled into bare points, with its creases of at
    least sharp_angle degrees as ground truth, as `sharplines sample` does. noise in s."""
    d = _sharplines.sample(os.fspath(mesh), points, noise, seed, sampling, sharp_angle, ambiguous_angle)
    return Shape(d["points"], Lines._from(d["ground_truth"]), d["spacing"])


@dataclass
class Scan(Shape):
    """A simulated scan (scan): also, per point, its view and whether it is a mixed pixel, and
    the scanner positions."""
    view: Optional[np.ndarray] = None
    mixed: Optional[np.ndarray] = None
    positions: Optional[np.ndarray] = None


def scan(mesh: Union[str, os.PathLike], views: int = 6, points: int = 50_000, positions=None,
         range_noise: float = 0.0, mixed_pixels: float = 0.0, misregistration: float = 0.0,
         max_incidence: float = 80.0, distance: float = 3.0, seed: int = 1, sharp_angle: float = 30.0,
         ambiguous_angle: float = 10.0) -> Scan:
    """A triangle mesh as a scanner's views see it, ray-cast with Embree, as `sharplines sample
    --scan` does (scan.hpp): views from seeded positions `distance` bounding radii away, or the
    (K, 3) `positions`; range noise along the rays and misregistration in s, mixed_pixels a
    share of the points. The ground truth is restricted to what the views saw."""
    d = _sharplines.scan(os.fspath(mesh), points, views, positions, range_noise, mixed_pixels, misregistration,
                         max_incidence, distance, seed, sharp_angle, ambiguous_angle)
    return Scan(d["points"], Lines._from(d["ground_truth"]), d["spacing"], None, d["view"], d["mixed"], d["positions"])


def evaluate(predicted: Union[Lines, Detection], ground_truth: Lines, tolerance: float = 0.0,
             which: str = "all") -> dict:
    """Precision, recall, F1, chamfer and Hausdorff distances of lines against ground truth, as
    `sharplines eval` scores them. tolerance 0: 2 s (the ground truth's spacing); which: "all",
    "sharp" or "border"."""
    if isinstance(predicted, Detection):
        predicted = predicted.lines
    return _sharplines.evaluate(predicted._to(), ground_truth._to(), tolerance, which)
