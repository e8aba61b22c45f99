"""Fold splits, the held-out volunteer's isolation, and `smoke` training end to end (resume, checkpoint)."""

from __future__ import annotations

import json
from pathlib import Path

import h5py
import pytest
import torch

from dopus_perception.checkpoint import load_checkpoint, read_checkpoint_info
from dopus_perception.training import train as train_module
from dopus_perception.training.data import DataError, fold_split
from dopus_perception.training.presets import get_preset
from dopus_perception.training.train import TrainError, TrainJob, train

SMALL = {"filters": [4, 8, 16, 32, 64]}


def _job(data: Path, out: Path, fold: int = 2, epochs: int = 6, resume: bool = False, **kw) -> TrainJob:
    return TrainJob(model="unet_bd", fold=fold, data=data, out=out, preset=get_preset("smoke", max_epochs=epochs),
                    resume=resume, device="cpu", quiet=True, model_kwargs=SMALL, command="pytest", **kw)


def test_fold_split_holds_the_volunteer_out_and_validates_on_training_volunteers(data_dir: Path):
    split = fold_split(data_dir, 1, val_fraction=0.25, seed=0)
    assert split.held_out == 1
    assert {r.volunteer for r in split.train} == {r.volunteer for r in split.val} == {0, 2}
    assert len(split.train) == 6 and len(split.val) == 2
    assert not {(r.path, r.index) for r in split.train} & {(r.path, r.index) for r in split.val}
    assert fold_split(data_dir, 1, 0.25, seed=0) == split  # seeded
    everyone = fold_split(data_dir, -1, 0.25, seed=0)
    assert everyone.held_out is None and everyone.train_volunteers == [0, 1, 2]
    with pytest.raises(DataError):
        fold_split(data_dir, 9, 0.25, seed=0)


def test_training_never_opens_the_held_out_file(data_dir: Path, tmp_path: Path, monkeypatch):
    opened: list[str] = []
    real = h5py.File

    def recording(name, *args, **kwargs):
        opened.append(Path(name).name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(h5py, "File", recording)
    metrics = train(_job(data_dir, tmp_path / "run", fold=1, epochs=2))
    assert opened and "volunteer_01.h5" not in opened
    assert set(opened) == {"volunteer_00.h5", "volunteer_02.h5"}
    assert metrics["train_volunteers"] == [0, 2] and metrics["fold"] == 1


def test_early_stopping_watches_the_validation_split_of_the_training_volunteers(data_dir, tmp_path, monkeypatch):
    seen: list[set[int]] = []
    losses = iter([0.5, 0.4, 0.45, 0.6, 0.7, 0.8, 0.9])

    def fake_validate(model, loader, precision, device):
        seen.append({r.volunteer for r in loader.dataset.refs})
        return next(losses), 0.5

    monkeypatch.setattr(train_module, "validate", fake_validate)
    job = _job(data_dir, tmp_path / "run", fold=1, epochs=20)
    job.preset.patience = 3
    metrics = train(job)
    assert seen and all(vols == {0, 2} for vols in seen)
    assert metrics["stop_reason"] == "early_stopping" and metrics["epochs_run"] == 5
    assert metrics["best_epoch"] == 2 and metrics["best_val_loss"] == 0.4
    assert read_checkpoint_info(tmp_path / "run" / "best.pt").provenance["best_epoch"] == 2


def test_smoke_training_lowers_the_loss_and_writes_its_outputs(data_dir: Path, tmp_path: Path):
    out = tmp_path / "run"
    metrics = train(_job(data_dir, out, epochs=6))
    hist = metrics["history"]
    assert len(hist) == 6 and metrics["finished"] and metrics["stop_reason"] == "max_epochs"
    assert hist[-1]["train_loss"] < 0.8 * hist[0]["train_loss"]
    assert metrics["best_val_loss"] < hist[0]["val_loss"]
    for name in ("best.pt", "last.pt", "metrics.json", "train.log"):
        assert (out / name).exists(), name
    assert json.loads((out / "metrics.json").read_text())["best_epoch"] == metrics["best_epoch"]
    model, info = load_checkpoint(out / "best.pt")
    prov = info.provenance
    assert info.model_name == "unet_bd" and info.input_size == (32, 32)
    assert prov["fold"] == 2 and prov["preset"]["name"] == "smoke" and prov["command"] == "pytest"
    assert prov["data_attrs"]["0"]["seed"] == 0 and prov["val_dice"] == metrics["best_val_dice"]
    assert "git_commit" in prov and prov["epochs"] == metrics["best_epoch"] and prov["data_seed"] == 0
    assert prov["epochs_run"] == 6 and prov["stop_reason"] == "max_epochs"


def test_resume_continues_to_the_same_result_as_one_run(data_dir: Path, tmp_path: Path):
    straight = train(_job(data_dir, tmp_path / "a", epochs=3))
    train(_job(data_dir, tmp_path / "b", epochs=2))
    resumed = train(_job(data_dir, tmp_path / "b", epochs=3, resume=True))
    assert [h["epoch"] for h in resumed["history"]] == [1, 2, 3]
    for a, b in zip(straight["history"], resumed["history"], strict=True):
        assert a["train_loss"] == pytest.approx(b["train_loss"], rel=1e-5)
        assert a["val_loss"] == pytest.approx(b["val_loss"], rel=1e-5)
    again = train(_job(data_dir, tmp_path / "b", epochs=3, resume=True))  # finished: nothing to do
    assert len(again["history"]) == 3


def test_resume_refuses_another_runs_state(data_dir: Path, tmp_path: Path):
    train(_job(data_dir, tmp_path / "a", epochs=1))
    with pytest.raises(TrainError):
        train(_job(data_dir, tmp_path / "a", fold=1, epochs=2, resume=True))


def test_fp16_weights_halve_the_checkpoint(data_dir: Path, tmp_path: Path):
    train(_job(data_dir, tmp_path / "a", epochs=1, fp16_weights=True))
    assert read_checkpoint_info(tmp_path / "a" / "best.pt").weights_dtype == "float16"
    model, _ = load_checkpoint(tmp_path / "a" / "best.pt")
    assert all(p.dtype == torch.float32 for p in model.parameters())


def test_bf16_autocast_training_runs(data_dir: Path, tmp_path: Path):
    job = _job(data_dir, tmp_path / "bf16", epochs=1)
    job.preset.precision = "bf16"
    job.preset.soft_labels = True
    metrics = train(job)
    assert 0.0 < metrics["history"][0]["train_loss"] < 1.0


def test_init_starts_from_the_checkpoints_weights_at_another_input_size(data_dir: Path, tmp_path: Path, monkeypatch):
    train(_job(data_dir, tmp_path / "a", epochs=2))
    init = tmp_path / "a" / "best.pt"
    start: dict[str, torch.Tensor] = {}
    real_epoch = train_module.Trainer._train_epoch

    def first_epoch_sees_init(self, epoch):
        if not start:
            start.update({k: v.clone() for k, v in self.model.state_dict().items()})
        return real_epoch(self, epoch)

    monkeypatch.setattr(train_module.Trainer, "_train_epoch", first_epoch_sees_init)
    job = _job(data_dir, tmp_path / "b", epochs=1, init=init)
    job.preset.input_size = 48
    train(job)
    init_model, _ = load_checkpoint(init)
    assert all(torch.equal(start[k], v) for k, v in init_model.state_dict().items())
    info = read_checkpoint_info(tmp_path / "b" / "best.pt")
    assert info.input_size == (48, 48)
    assert info.provenance["init_checkpoint"]["input_size"] == [32, 32]
    assert info.provenance["init_checkpoint"]["command"] == "pytest"


def test_init_refuses_another_network_and_a_bad_file(data_dir: Path, tmp_path: Path):
    train(_job(data_dir, tmp_path / "a", epochs=1))
    other = TrainJob(model="unet_b", fold=2, data=data_dir, out=tmp_path / "b", preset=get_preset("smoke"),
                     device="cpu", quiet=True, model_kwargs=SMALL, init=tmp_path / "a" / "best.pt")
    with pytest.raises(TrainError, match="unet_bd"):
        train(other)
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(TrainError, match="--init"):
        train(_job(data_dir, tmp_path / "c", epochs=1, init=tmp_path / "junk.pt"))
