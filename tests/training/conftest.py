"""Fixtures of the training tests."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from tests.training.helpers import make_volunteer


@pytest.fixture
def data_dir(tmp_path: Path) -> Path:
    """Three volunteers (0, 1, 2), four 20-frame sequences each, 48 x 48."""
    d = tmp_path / "data"
    for vid in range(3):
        make_volunteer(d, vid)
    return d


@pytest.fixture(autouse=True)
def one_thread():
    """One torch thread: tiny tensors gain nothing from two, and the shared CPU makes two threads spin."""
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)
