"""Segmentation-quality check (paper Sec. IV-C)."""

from __future__ import annotations

import numpy as np

from dopus_perception.quality import (
    REASON_NO_MASK,
    REASON_NO_VALID_TRACK,
    REASON_OK,
    REASON_TRACKS_OUTSIDE_MASK,
    assess_quality,
)
from dopus_perception.tracking import DopplerTracker


def _mask() -> np.ndarray:
    mask = np.zeros((320, 320), np.uint8)
    mask[90:111, 90:111] = 255  # vessel around (100, 100)
    return mask


def _tracks(centre: tuple[float, float], frames: int = 5):
    tracker = DopplerTracker()
    for _ in range(frames):
        tracks = tracker.update([centre])
    return tracks


def test_valid_centre_inside_mask_is_good() -> None:
    q = assess_quality(_tracks((100.0, 104.0)), _mask())
    assert q.good and q.reason_code == REASON_OK
    assert (q.tracks_total, q.tracks_valid, q.tracks_inside_mask) == (1, 1, 1)


def test_valid_centre_outside_mask_is_insufficient() -> None:
    q = assess_quality(_tracks((200.0, 100.0)), _mask())
    assert not q.good and q.reason_code == REASON_TRACKS_OUTSIDE_MASK
    assert "outside" in q.reason
    assert (q.tracks_valid, q.tracks_inside_mask) == (1, 0)


def test_x_is_column_and_y_is_row() -> None:
    mask = np.zeros((100, 200), np.uint8)
    mask[10, 150] = 255
    assert assess_quality(_tracks((150.0, 10.0)), mask).good
    assert not assess_quality(_tracks((10.0, 150.0)), mask).good  # outside the image: not inside


def test_no_valid_track_is_insufficient_even_inside_the_mask() -> None:
    q = assess_quality(_tracks((100.0, 100.0), frames=2), _mask())  # only 2 of 15 new
    assert not q.good and q.reason_code == REASON_NO_VALID_TRACK
    assert (q.tracks_total, q.tracks_valid) == (1, 0)
    assert assess_quality([], _mask()).reason_code == REASON_NO_VALID_TRACK


def test_missing_mask() -> None:
    q = assess_quality(_tracks((100.0, 100.0)), None)
    assert not q.good and q.reason_code == REASON_NO_MASK


def test_one_valid_track_inside_is_enough() -> None:
    tracker = DopplerTracker()
    for _ in range(5):
        tracks = tracker.update([(100.0, 100.0), (250.0, 250.0)])
    q = assess_quality(tracks, _mask())
    assert q.good and (q.tracks_valid, q.tracks_inside_mask) == (2, 1)
