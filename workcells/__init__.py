"""Workcell YAML files and their textures (shipped in the wheel as ``pickplace.workcells``)."""

__all__: list[str] = []  # data only: the files beside this module
