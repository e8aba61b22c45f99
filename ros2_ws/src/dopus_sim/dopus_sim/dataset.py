"""Training set: per volunteer two sweeps (radial, ulnar) cut into 20-frame (B-mode, Doppler, label) sequences.

Each volunteer gets one HDF5 file ``volunteer_XX.h5`` with

- ``bmode``, ``doppler``, ``label``: uint8 (N_seq, 20, 320, 320) — B-mode grey, grey-scale Doppler (HSV V
  of colour pixels, 0 elsewhere), artery label 0/255; split from the screen as the paper does
  (``dopus_perception.hsv.split_screen`` when importable, else the same steps here);
- per sequence: ``seq_sweep`` (int), ``seq_branch`` (bytes), ``seq_start_frame`` (int), and per frame
  ``time_s``, ``along_mm``, ``tilt_deg``, ``force_n`` (float32 (N_seq, 20));
- attributes: ``volunteer_id``, ``seed``, ``mm_per_px`` (lateral, axial at 320 × 320), ``sequence_length``,
  ``fps``, ``speed_mm_s``, ``complete``.

Generation is deterministic for a seed. A file is written as ``*.partial`` and renamed when complete;
a complete file is skipped on the next run (resumable).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import h5py
import numpy as np

from dopus_common import screen as geo
from dopus_common.progress import Progress
from dopus_sim.anatomy import BRANCHES, BUILTIN_IDS, make_volunteer
from dopus_sim.config import RenderConfig
from dopus_sim.sweep import SweepFrame, SweepPlan, sweep_frames

SEQ_LEN = 20
SIZE = 320


@dataclass
class DatasetSpec:
    """What to generate."""

    volunteers: list[int] = field(default_factory=lambda: list(BUILTIN_IDS))
    seed: int = 0
    frames: int | None = None        # frames per sweep (None: 400–500 at random)
    sequence_length: int = SEQ_LEN
    size: int = SIZE
    fps: float = 10.0
    speed_mm_s: float = 10.0


def _fallback_split(screen_bgr: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    bmode = cv2.cvtColor(screen_bgr[geo.BMODE_PANE.slices()], cv2.COLOR_BGR2GRAY)
    hsv = cv2.cvtColor(screen_bgr[geo.DOPPLER_PANE.slices()], cv2.COLOR_BGR2HSV)
    keep = cv2.inRange(hsv, (0, 100, 20), (255, 255, 255))
    doppler = cv2.bitwise_and(hsv[:, :, 2], keep)
    return (cv2.resize(bmode, (size, size), interpolation=cv2.INTER_AREA),
            cv2.resize(doppler, (size, size), interpolation=cv2.INTER_AREA))


def splitter(size: int = SIZE) -> Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """Screen -> (B-mode, Doppler) at network resolution: the perception package's split when available."""
    try:
        from dopus_perception.hsv import split_screen
    except ImportError:
        split_screen = None
    if split_screen is not None and size == SIZE:
        return split_screen
    return lambda screen_bgr: _fallback_split(screen_bgr, size)


def resize_label(label: np.ndarray, size: int = SIZE) -> np.ndarray:
    return cv2.resize(label, (size, size), interpolation=cv2.INTER_NEAREST)


def sweep_plans(spec: DatasetSpec, volunteer_id: int) -> list[SweepPlan]:
    """The two sweeps (radial, ulnar) of a volunteer, drawn from (seed, volunteer, sweep)."""
    vol = make_volunteer(volunteer_id)
    plans = []
    for k, branch in enumerate(BRANCHES):
        rng = np.random.default_rng([spec.seed, volunteer_id & 0xFFFFFFFF, k, 99])
        plans.append(SweepPlan.random(vol, branch, rng, spec.frames, spec.fps, spec.speed_mm_s))
    return plans


def _sequences(frames: Iterator[SweepFrame], length: int) -> Iterator[list[SweepFrame]]:
    chunk: list[SweepFrame] = []
    for frame in frames:
        chunk.append(frame)
        if len(chunk) == length:
            yield chunk
            chunk = []


class _Writer:
    """Appends sequences to the HDF5 datasets of one volunteer."""

    FRAME_FIELDS = ("time_s", "along_mm", "tilt_deg", "force_n")

    def __init__(self, h5: h5py.File, length: int, size: int) -> None:
        self.h5, self.n = h5, 0
        shape, chunks = (0, length, size, size), (1, length, size, size)
        for name in ("bmode", "doppler", "label"):
            h5.create_dataset(name, shape, maxshape=(None, length, size, size), dtype=np.uint8, chunks=chunks,
                              compression="gzip", compression_opts=1)
        for name in self.FRAME_FIELDS:
            h5.create_dataset(name, (0, length), maxshape=(None, length), dtype=np.float32)
        h5.create_dataset("seq_sweep", (0,), maxshape=(None,), dtype=np.int32)
        h5.create_dataset("seq_start_frame", (0,), maxshape=(None,), dtype=np.int32)
        h5.create_dataset("seq_branch", (0,), maxshape=(None,), dtype="S8")

    def append(self, seq: dict[str, np.ndarray], sweep: int, branch: str, start: int) -> None:
        i = self.n
        self.n += 1
        for name, value in seq.items():
            self.h5[name].resize(self.n, axis=0)
            self.h5[name][i] = value
        for name, value in (("seq_sweep", sweep), ("seq_start_frame", start), ("seq_branch", branch.encode())):
            self.h5[name].resize(self.n, axis=0)
            self.h5[name][i] = value


def _convert(chunk: list[SweepFrame], split, size: int) -> dict[str, np.ndarray]:
    pairs = [split(f.screen) for f in chunk]
    return {
        "bmode": np.stack([p[0] for p in pairs]), "doppler": np.stack([p[1] for p in pairs]),
        "label": np.stack([resize_label(f.label, size) for f in chunk]),
        "time_s": np.array([f.state.time_s for f in chunk], np.float32),
        "along_mm": np.array([f.state.along_mm for f in chunk], np.float32),
        "tilt_deg": np.array([f.state.tilt_deg for f in chunk], np.float32),
        "force_n": np.array([f.state.force_n for f in chunk], np.float32),
    }


class _Null:
    """A silent stream for Progress."""

    def write(self, _text: str) -> None:
        pass

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return False


def volunteer_file(out_dir: Path, volunteer_id: int) -> Path:
    return Path(out_dir) / f"volunteer_{volunteer_id:02d}.h5"


def is_complete(path: Path) -> bool:
    if not path.exists():
        return False
    try:
        with h5py.File(path, "r") as h5:
            return bool(h5.attrs.get("complete", False))
    except OSError:
        return False


def write_volunteer(out_dir: Path, volunteer_id: int, spec: DatasetSpec, cfg: RenderConfig | None = None,
                    show_progress: bool = True) -> Path:
    """Render both sweeps of one volunteer and write its HDF5 (skipped when already complete)."""
    final = volunteer_file(out_dir, volunteer_id)
    if is_complete(final):
        return final
    vol = make_volunteer(volunteer_id)
    plans = sweep_plans(spec, volunteer_id)
    total = sum(p.frames for p in plans)
    split = splitter(spec.size)
    partial = final.with_suffix(".h5.partial")
    bar = Progress(total, f"volunteer {volunteer_id:02d}", stream=None if show_progress else _Null())
    with h5py.File(partial, "w") as h5, bar:
        writer = _Writer(h5, spec.sequence_length, spec.size)
        for k, plan in enumerate(plans):
            for chunk in _sequences(sweep_frames(vol, plan, cfg), spec.sequence_length):
                writer.append(_convert(chunk, split, spec.size), k, plan.branch, chunk[0].state.index)
                bar.update(len(chunk), sequences=writer.n)
        mm_x, mm_y = geo.mm_per_px(spec.size, spec.size)
        h5.attrs.update({"volunteer_id": volunteer_id, "seed": spec.seed, "mm_per_px": [mm_x, mm_y],
                         "sequence_length": spec.sequence_length, "fps": spec.fps,
                         "speed_mm_s": spec.speed_mm_s, "sweeps": [p.branch for p in plans],
                         "sweep_frames": [p.frames for p in plans], "complete": True})
    partial.replace(final)
    return final


def generate(out_dir: Path | str, spec: DatasetSpec | None = None, cfg: RenderConfig | None = None,
             show_progress: bool = True) -> list[Path]:
    """Write one HDF5 per volunteer of ``spec`` into ``out_dir``; complete files are kept (resume)."""
    spec = spec or DatasetSpec()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return [write_volunteer(out, vid, spec, cfg, show_progress) for vid in spec.volunteers]
