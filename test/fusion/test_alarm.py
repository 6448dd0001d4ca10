"""The alarm gate (xen_core/fusion/alarm.py): threshold, hysteresis and k-of-n modes."""
from xen_core.fusion.alarm import AlarmGate


def test_alarm_gate_modes():
    s = [0.0, 2.0, 0.9, 0.4, 2.0, 2.0, 0.0]
    assert [AlarmGate().update(x, 1.0) for x in s] == [x > 1.0 for x in s]
    g = AlarmGate("hysteresis", 0.0, 0.5)
    assert [g.update(x, 1.0) for x in s] == [False, True, True, False, True, True, False]
    g = AlarmGate("k_of_n", k=2, n=3)
    assert [g.update(x, 1.0) for x in s] == [False, False, False, False, False, True, True]
