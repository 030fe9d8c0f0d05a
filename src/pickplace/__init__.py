"""pickplace: from raw stereo chessboard images to collision-free pick-and-place joint paths.

A fixed stereo camera watches a robot arm (eye-to-hand). The stages, each a library function and a
``pickplace <verb>`` CLI command that reads and writes files:

calibrate stereo -> calibrate handeye -> detect -> plan (with PRM roadmaps) -> bench; ``simulate``
renders synthetic rigs with ground truth, and ``demo`` chains all of it on a simulated workcell.

Conventions: ``T_a_b`` is the pose of frame b in frame a (4x4 float64), metres and radians inside.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("pickplace")
except PackageNotFoundError:  # pragma: no cover - running from a source tree without install
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
