"""The Table III model family: every network runs, trains, matches the paper's size, and recurs for real."""

from __future__ import annotations

import copy

import pytest
import torch

from dopus_perception.models import (
    MODEL_NAMES,
    MODELS,
    UnknownModelError,
    build_model,
    count_parameters,
)
from dopus_perception.models.blocks import SplitUpBlock, UpBlock, split_skip_concats
from dopus_perception.models.convgru import ConvGRU, ConvGRUCell

SIZE = 32  # smallest size divisible by 16 that still leaves a 2x2 bottleneck


def frames(n: int, seed: int = 0, batch: int = 1) -> list[torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return [torch.rand(batch, 2, SIZE, SIZE, generator=g) * 2 - 1 for _ in range(n)]


def test_registry_has_every_table_row() -> None:
    assert set(MODEL_NAMES) == {
        "unet_b", "unet_bd", "dopusnet0", "vesnet", "vesnet_plus", "unet_bd_rnn", "unet_plus",
        "dopusnet1", "dopusnet2", "dopusnet3", "dopusnet4",
    }


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_three_frame_sequence_forward_and_backward(name: str) -> None:
    torch.manual_seed(0)
    model = build_model(name).train()
    state, loss = None, torch.zeros(())
    for x in frames(3, batch=2):
        logits, state = model(x, state)
        assert logits.shape == (2, 1, SIZE, SIZE)
        assert (state is None) == (not model.recurrent)
        loss = loss + logits.square().mean()
    loss.backward()
    missing = [n for n, p in model.named_parameters() if p.grad is None or not torch.isfinite(p.grad).all()]
    assert not missing, f"parameters without a finite gradient: {missing[:5]}"


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_parameter_count_within_5_percent_of_table(name: str) -> None:
    ours = count_parameters(build_model(name))
    paper = MODELS[name].paper_params * 1e6
    assert abs(ours - paper) / paper <= 0.05, f"{name}: {ours} vs {paper:.0f}"


def test_dopusnet4_has_exactly_the_published_parameter_count() -> None:
    assert count_parameters(build_model("dopusnet4")) == 6_150_665


RECURRENT = [n for n in MODEL_NAMES if build_model(n).recurrent]


def test_the_recurrent_ones_are_the_rnn_rows() -> None:
    assert set(RECURRENT) == {n for n, s in MODELS.items() if "RNN" in s.top_encoder + s.bottom_encoder}


@pytest.mark.parametrize("name", RECURRENT)
def test_history_changes_the_output_and_reset_restores_it(name: str) -> None:
    torch.manual_seed(0)
    model = build_model(name).train()  # batch statistics: an untrained eval-mode net barely responds at all
    history, probe = frames(2, seed=1), frames(1, seed=2)[0]
    with torch.no_grad():
        fresh, _ = model(probe, None)
        _, state = model(history[0], None)
        _, state = model(history[1], state)
        after_history, _ = model(probe, state)
        zero_state = model.init_state(probe)
        after_reset, _ = model(probe, zero_state)
    assert (after_history - fresh).abs().max() > 1e-4
    torch.testing.assert_close(after_reset, fresh)


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_split_skip_concats_computes_the_same_function(name: str) -> None:
    """The inference rewrite (decoder concat + conv -> two summed convs) changes no output or state."""
    torch.manual_seed(0)
    model = build_model(name).train()
    with torch.no_grad():
        model(frames(1, seed=3, batch=2)[0])  # BN statistics that are not the identity
    model.eval()
    split = split_skip_concats(copy.deepcopy(model))
    assert not any(isinstance(m, UpBlock) for m in split.modules())
    assert sum(isinstance(m, SplitUpBlock) for m in split.modules()) == len(model.filters) - 1
    state = split_state = None
    with torch.no_grad():
        for x in frames(2, seed=4):
            (expected, state), (got, split_state) = model(x, state), split(x, split_state)
            torch.testing.assert_close(got, expected, atol=1e-5, rtol=1e-4)
            for a, b in zip(split_state or (), state or (), strict=True):
                torch.testing.assert_close(a, b, atol=1e-5, rtol=1e-4)


@pytest.mark.parametrize("name", [n for n in MODEL_NAMES if n not in RECURRENT])
def test_non_recurrent_models_ignore_state(name: str) -> None:
    model = build_model(name).eval()
    x = frames(1)[0]
    with torch.no_grad():
        a, sa = model(x, None)
        b, sb = model(x, ("ignored",))
    assert sa is None and sb is None and model.init_state(x) is None
    torch.testing.assert_close(a, b)


def test_bmode_only_unet_ignores_doppler() -> None:
    model = build_model("unet_b").eval()
    x = frames(1)[0]
    y = x.clone()
    y[:, 1] = -y[:, 1]
    with torch.no_grad():
        torch.testing.assert_close(model(x)[0], model(y)[0])


def test_doppler_matters_for_duplex_models() -> None:
    model = build_model("dopusnet4").eval()
    x = frames(1)[0]
    y = x.clone()
    y[:, 1] = -y[:, 1]
    with torch.no_grad():
        assert (model(x)[0] - model(y)[0]).abs().max() > 1e-4


def test_dopusnet1_decoder_takes_bottom_skips() -> None:
    """(1) differs from (3) only by the bottom-encoder skips: exactly the extra decoder input weights."""
    extra = sum(9 * f * f for f in (64, 32, 16, 8))  # first conv of each decoder level sees +f channels
    assert count_parameters(build_model("dopusnet1")) - count_parameters(build_model("dopusnet3")) == extra


def test_any_size_divisible_by_16_works_and_others_are_rejected() -> None:
    model = build_model("dopusnet4", filters=[4, 8, 8, 8, 16], gru_hidden=[8, 8, 16]).eval()
    with torch.no_grad():
        assert model(torch.zeros(1, 2, 48, 80))[0].shape == (1, 1, 48, 80)
        with pytest.raises(ValueError, match="divisible by 16"):
            model(torch.zeros(1, 2, 40, 40))
        with pytest.raises(ValueError, match="duplex"):
            model(torch.zeros(1, 3, 32, 32))


def test_unknown_model_and_bad_kwargs() -> None:
    with pytest.raises(UnknownModelError, match="dopusnet4"):
        build_model("dopusnet9")
    with pytest.raises(ValueError, match="bad arguments"):
        build_model("unet_b", no_such_arg=1)


def test_build_model_records_name_and_full_kwargs() -> None:
    model = build_model("dopusnet2", filters=[4, 8, 8, 8, 16], gru_hidden=[8, 8, 16])
    assert model.model_name == "dopusnet2"
    assert model.model_kwargs["bottom_rnn"] is True and model.model_kwargs["filters"] == [4, 8, 8, 8, 16]


def test_convgru_cell_is_equation_1() -> None:
    torch.manual_seed(0)
    cell = ConvGRUCell(3, 4, 3)
    for p in cell.parameters():
        torch.nn.init.normal_(p)
    x, h = torch.randn(1, 3, 5, 5), torch.randn(1, 4, 5, 5)
    wz, wr = cell.gates.weight[:4], cell.gates.weight[4:]
    bz, br = cell.gates.bias[:4], cell.gates.bias[4:]
    xh = torch.cat([x, h], 1)
    z = torch.sigmoid(torch.nn.functional.conv2d(xh, wz, bz, padding=1))
    r = torch.sigmoid(torch.nn.functional.conv2d(xh, wr, br, padding=1))
    h_tilde = torch.tanh(cell.candidate(torch.cat([x, r * h], 1)))
    expected = (1 - z) * h + z * h_tilde
    torch.testing.assert_close(cell(x, h), expected)


def test_convgru_stack_chains_layers_and_returns_every_state() -> None:
    gru = ConvGRU(6, [4, 4, 8], [3, 3, 5])
    x = torch.randn(2, 6, 4, 4)
    out, state = gru(x)
    assert out.shape == (2, 8, 4, 4) and [s.shape[1] for s in state] == [4, 4, 8]
    assert out is state[-1]
    with pytest.raises(ValueError):
        ConvGRU(6, [4, 4], [3])
