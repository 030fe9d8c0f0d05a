"""Fixtures of the viewer tests: the ur5_table workcell, inputs with known content and their scene."""

from __future__ import annotations

import pytest

from view._view_inputs import write_inputs


@pytest.fixture(scope="module")
def inputs(tmp_path_factory, ur5_table):
    return write_inputs(tmp_path_factory.mktemp("view"), ur5_table)


@pytest.fixture(scope="module")
def scene(inputs):
    from pickplace.stages import view_stage

    return view_stage("ur5_table", **inputs).result
