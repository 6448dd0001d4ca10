"""Evaluation of xen and the baselines: data sets, scoring many clips, metrics, events and reports (Sec. 6)."""
