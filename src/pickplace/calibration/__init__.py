"""Calibration: chessboard detection, stereo calibration, triangulation, capture sessions, hand-eye."""
