"""Fusion of the expert score streams (Sec. 5.2): stamp alignment, the Kalman filter, freshness and the alarm."""
