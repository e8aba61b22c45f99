"""Doppler centre extraction and the tracker (paper Sec. IV-B)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from dopus_perception.tracking import DopplerCentre, DopplerTracker, find_doppler_centres

MM_PER_PX = 0.14  # 30 px = 4.2 mm, as in the paper


def _image(blobs: list[tuple[int, int, int]], shape: tuple[int, int] = (320, 320)) -> np.ndarray:
    img = np.zeros(shape, np.uint8)
    for x, y, r in blobs:
        cv2.circle(img, (x, y), r, 200, -1)
    return img


def test_small_blobs_and_border_blobs_are_ignored() -> None:
    # radius 6 px = 0.84 mm (noise), radius 15 px = 2.1 mm (vessel), one vessel centred in the border
    img = _image([(60, 60, 6), (200, 150, 15), (5, 200, 12)])
    centres = find_doppler_centres(img, MM_PER_PX, min_radius_mm=1.2, border_px=10)
    assert len(centres) == 1
    c = centres[0]
    assert c.centre == pytest.approx((200, 150), abs=1.0)
    assert c.radius_mm == pytest.approx(15 * MM_PER_PX, abs=0.2)
    assert c.radius_px == pytest.approx(15, abs=1.0)


def test_radius_threshold_is_strict_and_in_mm() -> None:
    img = _image([(100, 100, 9), (200, 200, 10)])
    # at 0.14 mm/px the 9 px blob is ~1.26-1.4 mm and survives 1.2 mm; at 0.1 mm/px neither does
    assert len(find_doppler_centres(img, 0.14)) == 2
    assert find_doppler_centres(img, 0.1) == []


def test_anisotropic_spacing_scales_each_axis() -> None:
    img = _image([(160, 160, 10)])
    (c,) = find_doppler_centres(img, (0.3, 0.1), min_radius_mm=0.5)
    # a circle of 10 px is 3 mm wide and 1 mm tall: the enclosing circle in mm spans the wide axis
    assert c.radius_mm == pytest.approx(3.0, abs=0.35)
    assert c.centre == pytest.approx((160, 160), abs=1.0)
    with pytest.raises(ValueError):
        find_doppler_centres(img, (0.0, 0.1))


def test_two_vessels_keep_stable_ids_through_noise() -> None:
    rng = np.random.default_rng(0)
    tracker = DopplerTracker()
    ids_by_vessel: dict[str, set[int]] = {"a": set(), "b": set()}
    for frame in range(40):
        a = (100 + 0.5 * frame + rng.normal(0, 2), 150 + rng.normal(0, 2))
        b = (220 - 0.3 * frame + rng.normal(0, 2), 120 + rng.normal(0, 2))
        centres = [b, a] if frame % 2 else [a, b]  # detection order must not matter
        tracks = tracker.update(centres)
        assert len(tracks) == 2
        for t in tracks:
            ids_by_vessel["a" if abs(t.centre[0] - a[0]) < 15 else "b"].add(t.id)
    assert ids_by_vessel == {"a": {1}, "b": {2}}
    assert all(t.valid and not t.is_copy for t in tracks)


def test_vanishing_vessel_keeps_its_identity_with_copies() -> None:
    tracker = DopplerTracker()
    for _ in range(10):
        tracker.update([(100.0, 100.0), (200.0, 200.0)])
    for _ in range(5):  # vessel at (200, 200) loses its Doppler signal
        tracks = tracker.update([(101.0, 100.0)])
        gone = next(t for t in tracks if t.id == 2)
        assert gone.is_copy and gone.centre == (200.0, 200.0)
        assert gone.valid  # 10 of its last 15 entries are still new
    tracks = tracker.update([(101.0, 100.0), (205.0, 198.0)])
    back = next(t for t in tracks if t.id == 2)
    assert not back.is_copy and back.centre == (205.0, 198.0)
    assert [t.id for t in tracks] == [1, 2]


def test_track_of_only_copies_for_a_window_is_dropped() -> None:
    tracker = DopplerTracker(window=15)
    tracker.update([(100.0, 100.0)])
    for _ in range(14):
        assert len(tracker.update([])) == 1
    assert tracker.update([]) == []  # the 15 entries are now all copies


def test_two_centres_never_feed_one_track() -> None:
    tracker = DopplerTracker(max_distance_px=30)
    tracker.update([(100.0, 100.0)])
    tracks = tracker.update([(110.0, 100.0), (95.0, 100.0)])
    assert len(tracks) == 2
    old = next(t for t in tracks if t.id == 1)
    assert old.centre == (95.0, 100.0)  # the nearer one
    assert next(t for t in tracks if t.id == 2).centre == (110.0, 100.0)


def test_conflicts_are_resolved_globally_by_distance() -> None:
    tracker = DopplerTracker(max_distance_px=30)
    tracker.update([(100.0, 100.0), (120.0, 100.0)])
    # one centre at 118: nearest to track 2 (2 px) although track 1 (18 px) is also within T_d
    tracks = tracker.update([(118.0, 100.0)])
    by_id = {t.id: t for t in tracks}
    assert by_id[2].centre == (118.0, 100.0) and not by_id[2].is_copy
    assert by_id[1].is_copy


def test_centre_beyond_threshold_starts_a_new_track() -> None:
    tracker = DopplerTracker(max_distance_px=30)
    tracker.update([(100.0, 100.0)])
    tracks = tracker.update([(131.0, 100.0)])
    assert [(t.id, t.is_copy) for t in tracks] == [(1, True), (2, False)]


def test_accepts_centres_from_find_doppler_centres() -> None:
    tracker = DopplerTracker()
    (track,) = tracker.update([DopplerCentre(50.0, 60.0, 12.0, 1.7)])
    assert track.centre == (50.0, 60.0) and track.radius_px == 12.0


def _track_with_new_entries(new: int, window: int = 15):
    """A track whose last ``window`` entries hold ``new`` new ones (the rest copies)."""
    tracker = DopplerTracker(window=window)
    for _ in range(window):  # a long history, then refill the window
        tracker.update([(100.0, 100.0)])
    for i in range(window):
        tracks = tracker.update([(100.0, 100.0)] if i < new else [])
    (track,) = tracks
    assert track.new_count == new
    return track


@pytest.mark.parametrize(("new", "valid"), [(2, False), (3, True), (15, True), (1, False)])
def test_valid_at_20_percent_of_15(new: int, valid: bool) -> None:
    track = _track_with_new_entries(new)
    assert track.valid is valid
    assert track.new_fraction == pytest.approx(new / 15)


def test_young_track_counts_missing_entries_as_not_new() -> None:
    tracker = DopplerTracker()
    assert [tracker.update([(10.0, 10.0)])[0].valid for _ in range(3)] == [False, False, True]


def test_view_is_a_snapshot_with_radii() -> None:
    tracker = DopplerTracker()
    (track,) = tracker.update([DopplerCentre(50.0, 60.0, 12.0, 1.7)])
    view = track.view()
    tracker.update([])
    assert (view.is_copy, view.radius_mm, view.centre) == (False, 1.7, (50.0, 60.0))
    assert track.is_copy and track.radius_mm == 1.7  # a copy keeps the last radius


def test_config_yaml_lists_every_parameter() -> None:
    import dataclasses
    from pathlib import Path

    import yaml

    from dopus_common.config import from_dict
    from dopus_perception.tracking import TrackerConfig

    path = Path(__file__).parents[2] / "ros2_ws/src/dopus_perception/config/tracker.yaml"
    params = yaml.safe_load(path.read_text())["tracker"]["ros__parameters"]
    core = {f.name for f in dataclasses.fields(TrackerConfig)}
    assert core <= set(params)
    cfg = from_dict(TrackerConfig, {k: v for k, v in params.items() if k in core})
    assert DopplerTracker.from_config(cfg).window == 15
