"""The one reader of renamed keys (xen_core.config.current_keys): against hand-written dicts, a checkpoint with
the old keys and the shipped checkpoints (which keep theirs)."""
from __future__ import annotations

import pytest
import torch

from xen_core import config
from xen_core.experts import REGISTRY
from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint


def test_current_keys_renames_old_keys_and_keeps_the_rest(monkeypatch):
    monkeypatch.setitem(config.RENAMED_KEYS, "demo", {"old_rate": "rate", "gone": "kept"})
    d = {"a": 1, "old_rate": 10.0, "b": [2]}
    assert config.current_keys(d, "demo") == {"a": 1, "rate": 10.0, "b": [2]}
    assert d == {"a": 1, "old_rate": 10.0, "b": [2]}  # the input is not changed


def test_current_keys_prefers_the_current_name_when_both_are_there(monkeypatch):
    monkeypatch.setitem(config.RENAMED_KEYS, "demo", {"old_rate": "rate"})
    assert config.current_keys({"old_rate": 1.0, "rate": 2.0}, "demo") == {"rate": 2.0}


def test_current_keys_of_an_unknown_part_is_a_copy():
    d = {"x": 1}
    out = config.current_keys(d, "no such part")
    assert out == d and out is not d


def test_the_model_rate_has_one_name_in_every_part():
    assert config.current_keys({"a": 1, "rate_hz": 10.0}, "config") == {"a": 1, "model_rate_hz": 10.0}
    assert config.current_keys({"rate_hz": 20.0, "seed": 0}, "meta") == {"model_rate_hz": 20.0, "seed": 0}
    assert config.current_keys({"alpha": 0.95, "fs": 10.0}, "calibration") == {"alpha": 0.95, "model_rate_hz": 10.0}
    assert config.current_keys({"rate_hz": 10.0, "checkpoints": {}}, "clip_stamp") == {"model_rate_hz": 10.0,
                                                                                        "checkpoints": {}}
    assert all(config.RENAMED_KEYS[part][old] == "model_rate_hz"
               for part, old in (("config", "rate_hz"), ("meta", "rate_hz"), ("calibration", "fs"),
                                 ("clip_stamp", "rate_hz")))


def test_a_checkpoint_with_the_old_keys_loads_under_the_current_ones(tmp_path):
    e = {"mean": 0.0, "std": 1.0, "threshold": 1.0, "support": "real"}
    torch.save({"format": "xen-checkpoint", "version": 1, "expert": "scene",
                "config": {"size": [8, 8], "rate_hz": 20.0}, "state_dict": {"w": torch.ones(1)},
                "calibration": {"alpha": 0.95, "fs": 20.0, "experts": {"ffp": e}},
                "meta": {"rate_hz": 20.0, "seed": 1}}, tmp_path / "old.pt")
    ck = load_checkpoint(tmp_path / "old.pt")
    assert ck.config == {"size": [8, 8], "model_rate_hz": 20.0} and ck.meta == {"model_rate_hz": 20.0, "seed": 1}
    assert ck.calibration.model_rate_hz == 20.0
    ck.save(tmp_path / "new.pt")  # the writer writes the current names only
    d = torch.load(tmp_path / "new.pt", weights_only=True)
    assert "rate_hz" not in d["config"] and "rate_hz" not in d["meta"] and "fs" not in d["calibration"]
    assert d["config"]["model_rate_hz"] == d["meta"]["model_rate_hz"] == d["calibration"]["model_rate_hz"] == 20.0


# the xen checkpoints shipped in the repository (the registry's; not the fetched third-party weights beside them)
SHIPPED = sorted(p.stem for p in WEIGHTS_DIR.glob("*.pt")
                 if p.name in {s.checkpoint for s in REGISTRY.values() if s.checkpoint})


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_checkpoints_keep_their_old_keys_and_load_with_the_same_values(name):
    path = WEIGHTS_DIR / f"{name}.pt"
    raw = torch.load(path, map_location="cpu", weights_only=True)
    assert "fs" in raw["calibration"]  # not rewritten: the reader maps the old keys
    ck = load_checkpoint(path)
    for part, got in (("config", ck.config), ("meta", ck.meta)):
        renames = config.RENAMED_KEYS[part]
        assert not set(renames) & set(got)
        assert list(got) == [renames.get(k, k) for k in raw[part]]  # the same keys in the same order
        assert repr(got) == repr({renames.get(k, k): v for k, v in raw[part].items()})  # the same values (NaN too)
    assert ck.calibration.model_rate_hz == raw["calibration"]["fs"] == config.MODEL_RATE_HZ
    rates = [d["model_rate_hz"] for d in (ck.config, ck.meta) if "model_rate_hz" in d]
    assert rates and all(r == config.MODEL_RATE_HZ for r in rates)
    if name == "scene":
        assert "rate_hz" in raw["config"] and ck.config["model_rate_hz"] == raw["config"]["rate_hz"]
