"""Fusion of the expert score streams (Sec. 5.2): stamp order and alignment, the Kalman filter and the alarm."""
