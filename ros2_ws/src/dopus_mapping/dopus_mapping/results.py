"""The files of one compounded sweep: vessel and label volumes (NRRD), vessel mesh, heat map and a JSON summary.

:func:`write_results` finalises both compounders, scores the vessel against the label and writes
into ``out_dir``::

    vessel.nrrd, label.nrrd     both on the union box of the two volumes (same grid, so they overlay)
    vessel.stl (or .ply)        surface mesh of the vessel volume (world mm)
    surface_distance.png        the paper's Fig. 8a: vessel surface coloured by distance to the label
    compounding.json            the summary returned (see :func:`summarize`)
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dopus_mapping.compounding import Compounder, VoxelVolume
from dopus_mapping.mesh import voxel_surface_mesh, write_mesh
from dopus_mapping.nrrd import write_nrrd
from dopus_mapping.surface_distance import SurfaceDistances, aligned, dice_of, surface_distances_of, write_heatmap


@dataclass
class OutputOptions:
    mesh_format: str = "stl"
    nrrd_encoding: str = "gzip"
    smooth_iterations: int = 10
    heatmap_vmax_mm: float = 2.0


def _finite(value: float) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


@dataclass
class _Scored:
    """Both volumes finalised, cropped and aligned once; the scores computed from those arrays."""

    summary: dict[str, Any]
    occ_vessel: np.ndarray
    occ_label: np.ndarray
    origin_mm: np.ndarray
    distances: SurfaceDistances | None


def _score(vessel: Compounder, label: Compounder | None) -> _Scored:
    vol = vessel.finalize().cropped()
    lab = label.finalize().cropped() if label is not None else VoxelVolume(vol.voxel_mm)
    occ_v, occ_l, lo = aligned(vol, lab)
    voxel_mm3 = vol.voxel_mm ** 3
    n_vessel = int(np.count_nonzero(occ_v))
    summary: dict[str, Any] = {
        "frames": vessel.slices,
        "voxel_mm": vol.voxel_mm,
        "voxels": n_vessel,
        "volume_mm3": n_vessel * voxel_mm3,
        "compounding_time_s": vessel.time_s,
        "final_pass_time_s": vessel.final_time_s,
        "inserted_slices": vessel.inserted,
    }
    dist = None
    if label is not None:
        dist = surface_distances_of(occ_v, occ_l, lo, vol.voxel_mm)
        n_label = int(np.count_nonzero(occ_l))
        summary.update({
            "label_frames": label.slices,
            "label_voxels": n_label,
            "label_volume_mm3": n_label * voxel_mm3,
            "label_compounding_time_s": label.time_s,
            "volume_dice": dice_of(occ_v, occ_l) if n_label else None,
            "surface_distance_mm": {k: _finite(v) for k, v in dist.summary().items()},
        })
    if occ_v.size == 0:  # nothing compounded: a one-voxel empty grid keeps the files valid
        occ_v = occ_l = np.zeros((1, 1, 1), dtype=bool)
    return _Scored(summary, occ_v, occ_l, lo * vol.voxel_mm, dist)


def summarize(vessel: Compounder, label: Compounder | None) -> dict[str, Any]:
    """Voxel counts, volumes, compounding times and (with a label) volume Dice and surface distances."""
    return _score(vessel, label).summary


def write_results(out_dir: str | Path, vessel: Compounder, label: Compounder | None = None,
                  options: OutputOptions | None = None, extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """Finalise, score and write the sweep's files into ``out_dir``; returns the JSON summary."""
    opts = options or OutputOptions()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    scored = _score(vessel, label)
    summary, origin, voxel = scored.summary, scored.origin_mm, vessel.cfg.voxel_mm
    files = {"vessel_nrrd": write_nrrd(out / "vessel.nrrd", scored.occ_vessel.astype(np.uint8) * 255, voxel, origin,
                                       opts.nrrd_encoding, content="dopus vessel")}
    mesh = voxel_surface_mesh(scored.occ_vessel, voxel, origin, opts.smooth_iterations)
    files["vessel_mesh"] = write_mesh(out / f"vessel.{opts.mesh_format}", mesh)
    summary["triangles"] = int(len(mesh.faces))
    if scored.distances is not None:
        files["label_nrrd"] = write_nrrd(out / "label.nrrd", scored.occ_label.astype(np.uint8) * 255, voxel, origin,
                                         opts.nrrd_encoding, content="dopus label")
        files["heatmap_png"] = write_heatmap(out / "surface_distance.png", scored.distances, opts.heatmap_vmax_mm,
                                             voxel)
    summary["grid"] = {"origin_mm": [float(v) for v in origin], "shape": [int(n) for n in scored.occ_vessel.shape]}
    summary["files"] = {k: str(v) for k, v in files.items()}
    summary["write_time_s"] = time.perf_counter() - t0
    summary.update(extra or {})
    # written last and atomically: a reader that sees the file sees all of it and every other output
    tmp = out / "compounding.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2) + "\n")
    os.replace(tmp, out / "compounding.json")
    return summary
