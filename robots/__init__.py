"""URDF robots that pickplace owns (shipped in the wheel as ``pickplace.robots``)."""

__all__: list[str] = []  # data only: the files beside this module
