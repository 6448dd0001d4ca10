"""The one reader of renamed keys (xen_core.config.current_keys), against hand-written dicts."""
from __future__ import annotations

from xen_core import config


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
