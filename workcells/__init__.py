"""Workcell YAML files and their textures (shipped in the wheel as ``pickplace.workcells``)."""
