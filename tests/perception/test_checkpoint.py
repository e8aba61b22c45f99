"""Checkpoint round trip and clear errors for bad or mismatched files."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from dopus_perception.checkpoint import (
    CHECKPOINT_320,
    DEFAULT_CHECKPOINT,
    FORMAT_VERSION,
    NORMALISATION,
    CheckpointError,
    load_checkpoint,
    read_checkpoint_info,
    save_checkpoint,
)
from dopus_perception.models import build_model

SMALL = {"filters": [4, 8, 8, 8, 16], "gru_hidden": [8, 8, 16]}


def small_model(name: str = "dopusnet4", **kwargs) -> torch.nn.Module:
    torch.manual_seed(0)
    model = build_model(name, **{**SMALL, **kwargs})
    with torch.no_grad():  # non-default BN statistics, so that buffers are checked too
        for m in model.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                m.running_mean.uniform_(-0.1, 0.1)
                m.running_var.uniform_(0.5, 1.5)
    return model.eval()


def outputs(model: torch.nn.Module) -> torch.Tensor:
    x = torch.linspace(-1, 1, 2 * 32 * 32).reshape(1, 2, 32, 32)
    with torch.no_grad():
        return model(x)[0]


def test_round_trip_keeps_weights_and_metadata(tmp_path: Path) -> None:
    model = small_model()
    provenance = {"fold": 3, "epochs": 12, "data": "sim-v1", "dice": 0.71}
    path = save_checkpoint(tmp_path / "m.pt", model, input_size=(64, 96), provenance=provenance)
    loaded, info = load_checkpoint(path)
    assert info.model_name == "dopusnet4" and info.model_kwargs == model.model_kwargs
    assert info.input_size == (64, 96) and info.provenance == provenance
    assert info.normalisation == NORMALISATION and info.format_version == FORMAT_VERSION
    assert info.num_parameters == sum(p.numel() for p in model.parameters())
    assert not loaded.training
    torch.testing.assert_close(outputs(loaded), outputs(model))
    assert read_checkpoint_info(path).provenance == provenance


def test_fp16_storage_is_smaller_and_close(tmp_path: Path) -> None:
    model = small_model()
    full = save_checkpoint(tmp_path / "full.pt", model)
    half = save_checkpoint(tmp_path / "half.pt", model, fp16=True)
    assert half.stat().st_size < 0.75 * full.stat().st_size
    loaded, info = load_checkpoint(half)
    assert info.weights_dtype == "float16"
    assert all(p.dtype == torch.float32 for p in loaded.parameters())
    torch.testing.assert_close(outputs(loaded), outputs(model), atol=2e-2, rtol=2e-2)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="not found"):
        load_checkpoint(tmp_path / "nope.pt")


def test_not_a_torch_file(tmp_path: Path) -> None:
    path = tmp_path / "junk.pt"
    path.write_bytes(b"definitely not a checkpoint")
    with pytest.raises(CheckpointError, match="not a readable torch checkpoint"):
        load_checkpoint(path)


def test_torch_file_that_is_not_a_checkpoint(tmp_path: Path) -> None:
    path = tmp_path / "weights_only.pt"
    torch.save(small_model().state_dict(), path)
    with pytest.raises(CheckpointError, match="not a DopUS segmentation checkpoint"):
        load_checkpoint(path)


def tampered(tmp_path: Path, **changes) -> Path:
    path = save_checkpoint(tmp_path / "m.pt", small_model())
    payload = torch.load(path, weights_only=True)
    for key, value in changes.items():
        if value is None:
            payload.pop(key)
        else:
            payload[key] = value
    torch.save(payload, path)
    return path


def test_unknown_model(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="unknown model 'dopusnet9'"):
        load_checkpoint(tampered(tmp_path, model_name="dopusnet9"))


def test_kwargs_that_do_not_match_the_weights(tmp_path: Path) -> None:
    path = tampered(tmp_path, model_kwargs={**small_model().model_kwargs, "filters": [4, 8, 8, 8, 32]})
    with pytest.raises(CheckpointError, match="weights do not match model dopusnet4.*wrong shape"):
        load_checkpoint(path)


def test_weights_of_another_model(tmp_path: Path) -> None:
    path = tampered(tmp_path, model_name="dopusnet3")  # same kwargs build, but B-only top encoder
    with pytest.raises(CheckpointError, match="wrong shape"):
        load_checkpoint(path)
    path = tampered(tmp_path, model_name="dopusnet0", model_kwargs=SMALL)  # no GRUs: unexpected keys
    with pytest.raises(CheckpointError, match="unexpected"):
        load_checkpoint(path)


def test_kwargs_that_do_not_build(tmp_path: Path) -> None:
    path = tampered(tmp_path, model_kwargs={"no_such_argument": 1})
    with pytest.raises(CheckpointError, match="do not build"):
        load_checkpoint(path)


def test_missing_field_and_newer_version(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="lacks field.*input_size"):
        load_checkpoint(tampered(tmp_path, input_size=None))
    with pytest.raises(CheckpointError, match="format version 99"):
        load_checkpoint(tampered(tmp_path, format_version=99))


def test_wrong_or_unexpected_input_size(tmp_path: Path) -> None:
    path = save_checkpoint(tmp_path / "m.pt", small_model(), input_size=(320, 320))
    with pytest.raises(CheckpointError, match=r"trained at input size \(320, 320\), expected \(256, 256\)"):
        load_checkpoint(path, expected_input_size=(256, 256))
    with pytest.raises(CheckpointError, match="multiples of 16"):
        load_checkpoint(tampered(tmp_path, input_size=[300, 320]))
    with pytest.raises(CheckpointError, match="multiples of 16"):
        save_checkpoint(tmp_path / "x.pt", small_model(), input_size=(100, 100))


def test_unsupported_normalisation(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="normalisation"):
        load_checkpoint(tampered(tmp_path, normalisation={"scale": 1.0, "mean": 0.0, "std": 1.0}))


def test_model_not_from_the_registry(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="build_model"):
        save_checkpoint(tmp_path / "m.pt", torch.nn.Conv2d(2, 1, 1))


def test_default_checkpoint_lives_in_the_package() -> None:
    assert DEFAULT_CHECKPOINT.name == "dopusnet4.pt" and DEFAULT_CHECKPOINT.parent.name == "weights"


def test_the_320_weights_are_dopusnet4_fine_tuned_from_the_shipped_ones() -> None:
    info = read_checkpoint_info(CHECKPOINT_320)
    assert info.model_name == "dopusnet4" and info.input_size == (320, 320) and info.weights_dtype == "float16"
    init = info.provenance["init_checkpoint"]
    assert init["input_size"] == [128, 128] and init["path"].endswith("weights/dopusnet4.pt")
    assert info.provenance["held_out_volunteer"] is None  # trained on volunteers 0-6; 7-9 stay unseen
