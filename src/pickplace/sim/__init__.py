"""Simulator: synthetic stereo images of a workcell with exact ground truth."""
