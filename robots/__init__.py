"""URDF robots that pickplace owns (shipped in the wheel as ``pickplace.robots``)."""
