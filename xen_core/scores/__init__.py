"""Expert scores: calibration, normalisation, low-pass, temporal novelty and the score CSV formats (Sec. 5.1)."""
