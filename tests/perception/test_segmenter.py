"""Streaming segmenter: mask semantics, hidden state across frames, resets, backends, bad input."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from dopus_perception import inference
from dopus_perception.checkpoint import CheckpointError, save_checkpoint
from dopus_perception.inference import BackendError, InferenceRunner, bf16_supported, fold_batchnorm
from dopus_perception.models import build_model
from dopus_perception.segmenter import FrameError, Segmenter

SIZE = (32, 48)  # (height, width)
SMALL = {"filters": [4, 8, 8, 8, 16], "gru_hidden": [8, 8, 16]}


def small_model(name: str = "dopusnet4") -> torch.nn.Module:
    torch.manual_seed(0)
    model = build_model(name, **SMALL)
    for m in model.modules():  # BN statistics of some frames, so that the eval-mode net responds to input
        if isinstance(m, torch.nn.BatchNorm2d):
            m.momentum = None
    model.train()
    with torch.no_grad():
        model(torch.rand(4, 2, *SIZE) * 2 - 1)
    return model.eval()


def frame(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return (rng.integers(0, 256, SIZE, dtype=np.uint8), rng.integers(0, 256, SIZE, dtype=np.uint8))


def paired_steps(ref: Segmenter, fast: Segmenter, first_seed: int, frames: int, reset_at: int):
    """(reference output, backend output) per frame of one sequence, both reset at the start and at ``reset_at``."""
    for i in range(frames):
        if i in (0, reset_at):
            ref.reset()
            fast.reset()
        yield ref.step(*frame(first_seed + i)), fast.step(*frame(first_seed + i))


@pytest.fixture(scope="module")
def seg() -> Segmenter:
    return Segmenter(small_model(), device="cpu", backend="eager_fp32", input_size=SIZE)


def test_mask_is_the_thresholded_probability(seg: Segmenter) -> None:
    seg.reset()
    out = seg.step(*frame(0))
    assert out.mask.shape == out.prob.shape == SIZE
    assert out.mask.dtype == np.uint8 and out.prob.dtype == np.float32
    assert set(np.unique(out.mask)) <= {0, 255}
    assert np.all((out.prob >= 0) & (out.prob <= 1))
    np.testing.assert_array_equal(out.mask, np.where(out.prob > 0.5, 255, 0))
    assert out.inference_ms > 0 and 0 <= out.vessel_fraction <= 1


def test_output_matches_the_model_with_normalised_input(seg: Segmenter) -> None:
    model = small_model()
    bmode, doppler = frame(3)
    x = torch.from_numpy(np.stack([bmode, doppler])[None]).float() / 255
    with torch.no_grad():
        logits, _ = model((x - 0.5) / 0.5, None)
    seg.reset()
    out = seg.step(bmode, doppler)
    np.testing.assert_allclose(out.prob, torch.sigmoid(logits)[0, 0].numpy(), atol=1e-5)


def test_state_is_kept_between_frames_and_reset_on_new_sweep(seg: Segmenter) -> None:
    seg.reset()
    first = seg.step(*frame(1)).prob
    again = seg.step(*frame(1)).prob  # same frame, one frame of history
    assert np.abs(first - again).max() > 1e-5
    seg.reset()
    np.testing.assert_allclose(seg.step(*frame(1)).prob, first, atol=1e-6)
    assert seg.frames_since_reset == 1


def test_new_sweep_id_resets_the_state(seg: Segmenter) -> None:
    seg.reset()
    first = seg.step(*frame(1), sweep_id=7).prob
    seg.step(*frame(2), sweep_id=7)
    np.testing.assert_allclose(seg.step(*frame(1), sweep_id=8).prob, first, atol=1e-6)


@pytest.mark.parametrize(
    "bad",
    [np.zeros(SIZE, np.float32), np.zeros((SIZE[1], SIZE[0]), np.uint8), np.zeros((*SIZE, 3), np.uint8)],
    ids=["float", "transposed", "colour"],
)
def test_bad_frames_are_rejected(seg: Segmenter, bad: np.ndarray) -> None:
    with pytest.raises(FrameError):
        seg.step(bad, frame(0)[1])
    with pytest.raises(FrameError):
        seg.step(frame(0)[0], bad)


def test_segmenter_from_checkpoint(tmp_path: Path) -> None:
    path = save_checkpoint(tmp_path / "m.pt", small_model(), input_size=SIZE, provenance={"note": "test"})
    seg = Segmenter(path, device="cpu", backend="eager_fp32")
    assert seg.input_size == SIZE and seg.model_name == "dopusnet4" and seg.checkpoint.provenance == {"note": "test"}
    assert seg.step(*frame(0)).mask.shape == SIZE


def test_missing_checkpoint_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="not found"):
        Segmenter(tmp_path / "missing.pt", device="cpu", backend="eager_fp32")


def test_non_recurrent_model(tmp_path: Path) -> None:
    seg = Segmenter(small_model("unet_bd"), device="cpu", backend="eager_fp32", input_size=SIZE)
    assert not seg.recurrent
    a, b = seg.step(*frame(4)).prob, seg.step(*frame(4)).prob
    np.testing.assert_array_equal(a, b)


def test_unknown_or_unavailable_backend() -> None:
    with pytest.raises(BackendError, match="unknown backend"):
        InferenceRunner(small_model(), "tensorrt", SIZE)
    if not torch.cuda.is_available():
        with pytest.raises(BackendError, match="needs CUDA"):
            Segmenter(small_model(), device="auto", backend="cuda_fp32", input_size=SIZE)
    with pytest.raises(BackendError, match="not on the requested cpu"):
        Segmenter(small_model(), device="cpu", backend="cuda_fp32", input_size=SIZE)
        with pytest.raises(BackendError, match="needs CUDA"):
            InferenceRunner(small_model(), "cuda_fp32", SIZE)


def test_auto_picks_cuda_when_present_else_the_cpu_preference(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    assert inference.auto_backends("auto") == (inference.CUDA_DEFAULT,)
    runtime = "openvino" if inference.openvino_available() else "inductor"
    fastest = (f"{runtime}_bf16", f"{runtime}_fp32")
    assert inference.auto_backends("cpu")[0] in fastest
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    assert inference.auto_backends("auto") == inference.auto_backends("cpu")


def test_auto_falls_back_when_a_backend_fails(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(inference, "auto_backends", lambda device: ("cuda_fp32", "eager_fp32"))
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    runner = inference.make_runner(small_model(), "auto", SIZE, "auto")
    assert runner.name == "eager_fp32"


def test_auto_leaves_openvino_out_when_it_is_not_installed(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(inference, "openvino_available", lambda: False)
    assert inference.auto_backends("cpu") and all("openvino" not in n for n in inference.auto_backends("cpu"))
    with pytest.raises(BackendError, match="needs the openvino package"):
        InferenceRunner(small_model(), "openvino_fp32", SIZE)


@pytest.mark.parametrize("name", ["openvino_fp32", "openvino_bf16"])
def test_openvino_backend_carries_the_state_and_agrees_with_eager(seg: Segmenter, name: str) -> None:
    """The model converted once with static shapes; state fed back frame to frame, reset, threads as torch's."""
    if "bf16" in name and not bf16_supported():
        pytest.skip("CPU without native bf16")
    fast = Segmenter(small_model(), device="cpu", backend=name, input_size=SIZE)
    assert fast.runner._fn.compiled.get_property("INFERENCE_NUM_THREADS") == torch.get_num_threads()
    for ref, out in paired_steps(seg, fast, first_seed=30, frames=4, reset_at=3):
        assert out.mask.dtype == np.uint8 and out.prob.dtype == np.float32 and out.mask.shape == SIZE
        np.testing.assert_allclose(out.prob, ref.prob, atol=1e-4 if name.endswith("fp32") else 0.03)
        np.testing.assert_array_equal(out.mask, np.where(out.prob > 0.5, 255, 0))


def test_openvino_backend_keeps_the_state_inside_and_refuses_a_stale_one() -> None:
    runner = InferenceRunner(small_model(), "openvino_fp32", SIZE)
    x = runner.to_tensor(*frame(50))
    zero = runner.init_state()
    assert len(zero) == 1 and isinstance(zero[0], inference.KeptState)
    first, _, state = runner.run(x, zero)
    second, _, newer = runner.run(x, state)
    assert (second - first).abs().max() > 1e-5  # the history was carried inside the model
    torch.testing.assert_close(runner.run(x, runner.init_state())[0], first)  # a new sweep starts from zeros
    with pytest.raises(BackendError, match="continues only from the state its last run returned"):
        runner.run(x, newer)  # two runs old
    with pytest.raises(BackendError, match="continues only from"):
        runner.run(x, ())


def test_openvino_conversion_sends_no_usage_telemetry(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The converter's telemetry writes its client id and counters under ~/intel before it sends anything."""
    monkeypatch.setenv("HOME", str(tmp_path))
    InferenceRunner(small_model(), "openvino_fp32", SIZE)
    assert not (tmp_path / "intel").exists()


def test_openvino_backend_runs_a_model_without_state() -> None:
    model = small_model("unet_bd")
    ref = Segmenter(model, device="cpu", backend="eager_fp32", input_size=SIZE).step(*frame(40))
    out = Segmenter(model, device="cpu", backend="openvino_fp32", input_size=SIZE).step(*frame(40))
    np.testing.assert_allclose(out.prob, ref.prob, atol=1e-4)


def test_batchnorm_folding_is_exact() -> None:
    model = small_model()
    x = torch.rand(1, 2, *SIZE) * 2 - 1
    with torch.no_grad():
        expected = model(x)[0]
        folded = fold_batchnorm(model)
        assert not any(isinstance(m, torch.nn.BatchNorm2d) for m in folded.modules())
        torch.testing.assert_close(folded(x)[0], expected, atol=1e-5, rtol=1e-4)


@pytest.mark.skipif(not bf16_supported(), reason="CPU without native bf16")
@pytest.mark.parametrize("backend", ["eager_bf16", "jit_bf16"])
def test_bf16_backends_agree_with_fp32(seg: Segmenter, backend: str) -> None:
    fast = Segmenter(small_model(), device="cpu", backend=backend, input_size=SIZE)
    seg.reset()
    for i in range(3):  # three frames: the recurrent state goes through the backend too
        ref, out = seg.step(*frame(10 + i)), fast.step(*frame(10 + i))
        np.testing.assert_allclose(out.prob, ref.prob, atol=0.03)


@pytest.mark.slow
def test_inductor_backend_compiles_once_and_agrees(seg: Segmenter, monkeypatch: pytest.MonkeyPatch) -> None:
    """The default CPU backend: compiled at construction, no recompilation across frames and resets."""
    name = "inductor_bf16" if bf16_supported() else "inductor_fp32"
    fast = Segmenter(small_model(), device="cpu", backend=name, input_size=SIZE)
    monkeypatch.setattr(torch._dynamo.config, "error_on_recompile", True)
    for ref, out in paired_steps(seg, fast, first_seed=20, frames=3, reset_at=2):
        np.testing.assert_allclose(out.prob, ref.prob, atol=0.03)


def test_frames_of_another_size_are_resized_and_the_mask_keeps_their_size(seg: Segmenter) -> None:
    rng = np.random.default_rng(5)
    big = (2 * SIZE[0], 2 * SIZE[1])
    bmode, doppler = (rng.integers(0, 256, big, dtype=np.uint8) for _ in range(2))
    seg.reset()
    out = seg.step(bmode, doppler)
    assert out.mask.shape == out.prob.shape == big
    np.testing.assert_array_equal(out.mask, np.where(out.prob > 0.5, 255, 0))
