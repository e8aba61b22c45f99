"""Scoring a compounded volume against the compounded label: volume Dice, surface distances, heat map.

Both volumes lie on the same world-anchored lattice (see ``dopus_mapping.compounding``), so they are
compared voxel by voxel on the union of their boxes.

Surface distance (exact Euclidean, in mm)
    Surface voxels are vessel voxels with an empty 6-neighbour. The distance from each predicted
    surface voxel p to the nearest label surface voxel is computed exactly by splitting the 3D
    squared distance into an in-slice and an across-slice term: for every slice k of the label
    surface along one axis, ``cv2.distanceTransform`` (L2, precise mask = exact EDT) gives the
    squared in-slice distance map D_k; then d(p)² = min_k (D_k(p_yz) + (p_x − k)²) · voxel².
    Mean, max and 95th percentile are reported from prediction to label (the paper's offset of the
    segmentation from the ground truth), and the symmetric mean / Hausdorff distance as well.

Heat map (the paper's Fig. 8a)
    The predicted surface points coloured by their distance (jet, 0 … ``vmax_mm``), orthographic
    projection onto the plane of the two principal axes of the points, drawn far to near.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from dopus_mapping.compounding import VoxelVolume, occupied_box, surface_mask


def aligned(a: VoxelVolume, b: VoxelVolume) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Boolean occupancies of ``a`` and ``b`` on the union of their boxes, and that box's lattice offset."""
    if a.voxel_mm != b.voxel_mm:
        raise ValueError(f"volumes have different voxel sizes ({a.voxel_mm} vs {b.voxel_mm} mm)")
    boxes = [(v.offset, v.offset + np.array(v.shape)) for v in (a, b) if v.data.size]
    if not boxes:
        empty = np.zeros((0, 0, 0), dtype=bool)
        return empty, empty, np.zeros(3, dtype=np.int64)
    lo = np.min([bx[0] for bx in boxes], axis=0)
    hi = np.max([bx[1] for bx in boxes], axis=0)
    out = []
    for v in (a, b):
        occ = np.zeros(tuple(int(n) for n in hi - lo), dtype=bool)
        if v.data.size:
            s = v.offset - lo
            e = s + np.array(v.shape)
            occ[s[0]:e[0], s[1]:e[1], s[2]:e[2]] = v.data > 0
        out.append(occ)
    return out[0], out[1], lo


def dice_of(occ_a: np.ndarray, occ_b: np.ndarray) -> float:
    """Dice 2|A∩B| / (|A| + |B|) of two aligned boolean volumes (1.0 when both are empty)."""
    total = int(np.count_nonzero(occ_a)) + int(np.count_nonzero(occ_b))
    return 1.0 if total == 0 else 2.0 * int(np.count_nonzero(occ_a & occ_b)) / total


def volume_dice(a: VoxelVolume, b: VoxelVolume) -> float:
    """Dice of two volumes on the same lattice (1.0 when both are empty)."""
    occ_a, occ_b, _ = aligned(a.cropped(), b.cropped())
    return dice_of(occ_a, occ_b)


def _distance_exact(target: np.ndarray, query: np.ndarray, chunk: int = 2048) -> np.ndarray:
    """Exact distances (voxels) from ``query`` (N, 3) to the true voxels of a non-empty ``target``."""
    axis = int(np.argmin(target.shape))
    order = [axis] + [i for i in range(3) if i != axis]
    tgt = np.transpose(target, order)
    q = query[:, order]
    d2 = np.empty(tgt.shape, dtype=np.float32)
    for k in range(tgt.shape[0]):
        if tgt[k].any():
            dist = cv2.distanceTransform((~tgt[k]).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
            d2[k] = dist * dist
        else:
            d2[k] = np.inf
    ks = np.arange(tgt.shape[0], dtype=np.float32)[:, None]
    out = np.empty(len(q))
    for start in range(0, len(q), chunk):
        part = q[start:start + chunk]
        inplane = d2[:, part[:, 1], part[:, 2]]                 # (n_slices, n)
        out[start:start + chunk] = np.sqrt(np.min(inplane + (ks - part[:, 0].astype(np.float32)) ** 2, axis=0))
    return out


def distance_to_mask(target: np.ndarray, query: np.ndarray, window: int = 64) -> np.ndarray:
    """Exact Euclidean distance (voxels) from integer points ``query`` (N, 3) to the nearest true voxel of ``target``.

    ``inf`` when ``target`` is empty. Long volumes are done in slabs of ``window`` voxels along
    their longest axis against the targets within ``window`` of the slab, cropped to where they
    are: a distance found <= ``window`` is exact (anything outside is farther); the few others
    are computed against the whole target.
    """
    query = np.asarray(query, dtype=np.int64).reshape(-1, 3)
    if query.size == 0:
        return np.zeros(0)
    if not target.any():
        return np.full(len(query), np.inf)
    axis = int(np.argmax(target.shape))
    n = target.shape[axis]
    if n <= 3 * window:
        return _distance_exact(target, query)
    out = np.full(len(query), np.inf)
    for start in range(0, n, window):
        sel = np.flatnonzero((query[:, axis] >= start) & (query[:, axis] < start + window))
        if sel.size == 0:
            continue
        lo = max(0, start - window)
        box = [slice(None)] * 3
        box[axis] = slice(lo, min(n, start + 2 * window))
        near = occupied_box(target[tuple(box)])
        if near is None:
            continue
        q = query[sel]
        c_lo = np.minimum([b.start for b in near], q.min(axis=0))
        c_hi = np.maximum([b.stop for b in near], q.max(axis=0) + 1)
        c_lo[axis], c_hi[axis] = lo, box[axis].stop
        crop = target[c_lo[0]:c_hi[0], c_lo[1]:c_hi[1], c_lo[2]:c_hi[2]]
        d = _distance_exact(crop, query[sel] - c_lo)
        out[sel] = np.where(d <= window, d, np.inf)
    rest = np.flatnonzero(~np.isfinite(out))
    if rest.size:
        out[rest] = _distance_exact(target, query[rest])
    return out


@dataclass
class SurfaceDistances:
    """Distances (mm) from each predicted surface voxel (``points_mm``) to the label surface."""

    points_mm: np.ndarray
    distances_mm: np.ndarray
    mean_mm: float
    max_mm: float
    p95_mm: float
    symmetric_mean_mm: float
    hausdorff_mm: float

    def summary(self) -> dict[str, float]:
        return {"mean_mm": self.mean_mm, "max_mm": self.max_mm, "p95_mm": self.p95_mm,
                "symmetric_mean_mm": self.symmetric_mean_mm, "hausdorff_mm": self.hausdorff_mm}


def _stats(d: np.ndarray) -> tuple[float, float, float]:
    if d.size == 0 or not np.all(np.isfinite(d)):
        return float("nan"), float("nan"), float("nan")
    return float(d.mean()), float(d.max()), float(np.percentile(d, 95))


def surface_distances(pred: VoxelVolume, label: VoxelVolume) -> SurfaceDistances:
    """Surface distances of ``pred`` to ``label`` (NaN statistics when either is empty)."""
    occ_p, occ_l, lo = aligned(pred.cropped(), label.cropped())
    return surface_distances_of(occ_p, occ_l, lo, pred.voxel_mm)


def surface_distances_of(occ_p: np.ndarray, occ_l: np.ndarray, lo: np.ndarray, voxel_mm: float) -> SurfaceDistances:
    """Surface distances of two aligned boolean volumes whose voxel [0, 0, 0] has lattice index ``lo``."""
    if occ_p.size == 0:
        return SurfaceDistances(np.zeros((0, 3)), np.zeros(0), *([float("nan")] * 5))
    surf_p, surf_l = surface_mask(occ_p), surface_mask(occ_l)
    idx_p, idx_l = np.argwhere(surf_p), np.argwhere(surf_l)
    d_pl = distance_to_mask(surf_l, idx_p) * voxel_mm
    d_lp = distance_to_mask(surf_p, idx_l) * voxel_mm
    mean, dmax, p95 = _stats(d_pl)
    sym_mean, hd, _ = _stats(np.concatenate([d_pl, d_lp]))
    return SurfaceDistances((idx_p + lo) * voxel_mm, d_pl, mean, dmax, p95, sym_mean, hd)


# --- heat map -------------------------------------------------------------------------------------
def _principal_axes(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    centre = points.mean(axis=0)
    if len(points) < 3:
        return centre, np.eye(3)
    _, _, vt = np.linalg.svd(points - centre, full_matrices=False)
    axes = vt if vt.shape[0] == 3 else np.eye(3)
    if np.linalg.det(axes) < 0:
        axes[2] = -axes[2]
    return centre, axes


def _colour_bar(img: np.ndarray, x: int, y0: int, y1: int, vmax: float) -> None:
    values = np.linspace(255, 0, y1 - y0).astype(np.uint8)[:, None]
    bar = cv2.applyColorMap(values, cv2.COLORMAP_JET)
    img[y0:y1, x:x + 18] = bar[:, None, 0, :]
    cv2.rectangle(img, (x, y0), (x + 18, y1), (0, 0, 0), 1)
    for frac in (0.0, 0.5, 1.0):
        y = int(round(y1 - frac * (y1 - y0)))
        cv2.putText(img, f"{frac * vmax:.2f} mm", (x + 24, y + 4), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1,
                    cv2.LINE_AA)


def render_heatmap(points_mm: np.ndarray, distances_mm: np.ndarray, vmax_mm: float = 2.0,
                   voxel_mm: float = 0.2, width: int = 1000, title: str = "", max_points: int = 80_000) -> np.ndarray:
    """BGR image of surface points coloured by distance (orthographic view on their principal plane)."""
    margin, bar_w = 40, 110
    if len(points_mm) > max_points:  # evenly thinned: the picture does not change, the drawing time does
        keep = np.linspace(0, len(points_mm) - 1, max_points).astype(np.int64)
        points_mm, distances_mm = points_mm[keep], distances_mm[keep]
    if len(points_mm) == 0:
        img = np.full((240, width, 3), 255, np.uint8)
        cv2.putText(img, "no vessel surface", (margin, 120), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (0, 0, 0), 2)
        return img
    centre, axes = _principal_axes(points_mm)
    proj = (points_mm - centre) @ axes.T
    extent = np.maximum(proj.max(axis=0) - proj.min(axis=0), voxel_mm)
    scale = (width - 2 * margin - bar_w) / extent[0]
    height = int(np.clip(extent[1] * scale + 2 * margin + 30, 220, 900))
    scale = min(scale, (height - 2 * margin - 30) / extent[1])
    img = np.full((height, width, 3), 255, np.uint8)
    px = ((proj[:, 0] - proj[:, 0].min()) * scale + margin).astype(int)
    py = ((proj[:, 1].max() - proj[:, 1]) * scale + margin + 30).astype(int)
    values = np.clip(np.nan_to_num(distances_mm, nan=vmax_mm, posinf=vmax_mm) / vmax_mm, 0, 1)
    colours = cv2.applyColorMap((values * 255).astype(np.uint8)[:, None], cv2.COLORMAP_JET)[:, 0, :]
    radius = max(1, int(round(0.8 * voxel_mm * scale)))
    for i in np.argsort(-proj[:, 2]):  # far to near
        cv2.circle(img, (int(px[i]), int(py[i])), radius, tuple(int(c) for c in colours[i]), -1)
    _colour_bar(img, width - bar_w + 10, margin + 30, height - margin, vmax_mm)
    ten_mm = int(round(10 * scale))
    cv2.line(img, (margin, height - 15), (margin + ten_mm, height - 15), (0, 0, 0), 2)
    cv2.putText(img, "10 mm", (margin + ten_mm + 6, height - 10), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1)
    cv2.putText(img, title, (margin, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (0, 0, 0), 1, cv2.LINE_AA)
    return img


def write_heatmap(path: str | Path, distances: SurfaceDistances, vmax_mm: float = 2.0, voxel_mm: float = 0.2,
                  title: str | None = None) -> Path:
    """PNG heat map of :func:`surface_distances` (title: mean/max distance unless given)."""
    if title is None:
        title = (f"surface distance to label: mean {distances.mean_mm:.2f} mm, max {distances.max_mm:.2f} mm"
                 if distances.points_mm.size else "surface distance to label")
    img = render_heatmap(distances.points_mm, distances.distances_mm, vmax_mm, voxel_mm, title=title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), img):
        raise OSError(f"could not write {path}")
    return path
