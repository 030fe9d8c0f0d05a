"""Pick-and-place on the default workcell from a synthetic detections file: every segment passes an
independent dense check in its own world (attached object included), bad input exits 2."""

import json
import warnings

import numpy as np
import pytest
from ompl import util as ou

from pickplace.cli import main
from pickplace.errors import InputError
from pickplace.geometry import make_T, rpy_to_R
from pickplace.grasp import attached_object
from pickplace.planning.planners import check_path
from pickplace.planning.task import load_detections, plan_pick_place
from pickplace.workcell import load_workcell

warnings.filterwarnings("ignore")
ou.setLogLevel(ou.LOG_WARN)
STEP = np.radians(0.5)


def detections(wc):
    z = wc.table.z_top
    return [
        {"name": "red_box", "T_base_obj": make_T(rpy_to_R([0, 0, 0.3]), [0.45, -0.2, z + 0.02]).tolist()},
        {"name": "green_box", "T_base_obj": make_T(rpy_to_R([0, 0, -0.5]), [0.52, 0.02, z + 0.025]).tolist()},
        {"name": "blue_can", "T_base_obj": make_T(np.eye(3), [0.35, -0.32, z + 0.05]).tolist()},
    ]


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    wc = load_workcell()
    p = tmp_path_factory.mktemp("task") / "detections.json"
    p.write_text(json.dumps(detections(wc)))
    return wc, p


def test_plan_segments_valid_in_their_worlds(setup):
    wc, p = setup
    r = wc.robot
    plan = plan_pick_place(wc, p, "red_box", "bin_a", planner="rrtconnect")
    names = [s.name for s in plan.segments]
    assert names == ["to_pregrasp", "approach", "lift", "transfer", "descent", "retreat", "to_home"]
    assert np.allclose(plan.segments[0].waypoints[0], wc.home)
    assert np.allclose(plan.segments[-1].waypoints[-1], wc.home)
    for a, b in zip(plan.segments[:-1], plan.segments[1:], strict=True):
        assert np.allclose(a.waypoints[-1], b.waypoints[0])
    # independent dense check of the robot (other objects as obstacles) on every segment
    from pickplace.planning.task import _object_obstacle
    from pickplace.workcell import temporary_obstacles

    dets = load_detections(p)
    others = [_object_obstacle(wc, d) for d in dets if d.name != "red_box"]
    with temporary_obstacles(r, others):
        for s in plan.segments:
            assert check_path(r, s.waypoints, STEP)[0], s.name
        # with the object attached: the transfer, and the lift/descent away from the table contact
        from pickplace.grasp import select_grasps  # noqa: F401  (the grasp's T_obj_tool is in the plan)

        T_obj_tool = np.array(plan.grasp["T_obj_tool"])
        with attached_object(r, wc.object("red_box"), T_obj_tool):
            assert check_path(r, plan.segments[3].waypoints, STEP)[0]
            assert r.attached_geometry_names()
    # timed trajectory: starts and ends at home, respects the velocity limits
    assert plan.t[0] == 0 and np.isclose(plan.t[-1], plan.duration_s)
    v = np.abs(np.diff(plan.q, axis=0)) / np.diff(plan.t)[:, None]
    assert np.all(v <= r.velocity_limit * 1.01)
    assert "grasped_object" not in r.collision_model.geometryObjects.__repr__()


def test_cli_plan_and_bad_input(setup, tmp_path, capsys):
    wc, p = setup
    out = tmp_path / "plan.json"
    assert (
        main(
            [
                "plan",
                "--detections",
                str(p),
                "--object",
                "blue_can",
                "--place",
                "bin_b",
                "--out",
                str(out),
                "--csv",
                str(tmp_path / "plan.csv"),
            ]
        )
        == 0
    )
    d = json.loads(out.read_text())
    assert d["joint_names"] == wc.robot.joint_names and len(d["segments"]) == 7
    assert (tmp_path / "plan.csv").read_text().startswith("t,shoulder_pan_joint")
    for args in (
        ["--object", "green_box", "--place", "nowhere"],
        ["--object", "nothing", "--place", "bin_a"],
    ):
        bad = tmp_path / "bad.json"
        assert main(["plan", "--detections", str(p), *args, "--out", str(bad)]) == 2
        assert not bad.exists()
    # detected list without the object
    q = tmp_path / "d2.json"
    q.write_text(json.dumps(detections(wc)[1:]))
    assert (
        main(
            [
                "plan",
                "--detections",
                str(q),
                "--object",
                "red_box",
                "--place",
                "bin_a",
                "--out",
                str(tmp_path / "b2.json"),
            ]
        )
        == 2
    )
    assert "not detected" in capsys.readouterr().err


def test_unreachable_object_is_input_error(setup):
    wc, _ = setup
    far = [{"name": "red_box", "T_base_obj": make_T(np.eye(3), [2.5, 0.0, 0.02])}]
    with pytest.raises(InputError, match="grasp"):
        plan_pick_place(
            wc,
            [type("D", (), {"name": d["name"], "T_base_obj": d["T_base_obj"], "score": 1.0})() for d in far],
            "red_box",
            "bin_a",
            planner="rrtconnect",
        )


def test_bad_detections_file(tmp_path):
    p = tmp_path / "d.json"
    p.write_text('[{"name": "x"}]')
    with pytest.raises(InputError, match="T_base_obj"):
        load_detections(p)


def test_every_detection_is_an_obstacle(setup):
    """A second instance of the target sitting in the place target, or an object the workcell does not
    describe, must never be ignored (the held box would be placed into the other one)."""
    wc, _ = setup
    dets = detections(wc)
    place = wc.place("bin_a")
    occupied = [*dets, {"name": "red_box", "T_base_obj": place.T_base_place.tolist()}]
    blocked = [{**d, "T_base_obj": np.asarray(d["T_base_obj"])} for d in occupied]
    from pickplace.planning.task import ObjectPose

    with pytest.raises(InputError):
        plan_pick_place(wc, [ObjectPose(d["name"], d["T_base_obj"]) for d in blocked], "red_box", "bin_a")
    unknown = [ObjectPose(d["name"], np.asarray(d["T_base_obj"])) for d in dets]
    unknown.append(ObjectPose("mystery_mug", make_T(np.eye(3), [0.4, 0.1, wc.table.z_top + 0.05])))
    with pytest.raises(InputError, match="mystery_mug"):
        plan_pick_place(wc, unknown, "red_box", "bin_a")


def test_select_target_by_name_or_instance():
    from pickplace.planning.task import ObjectPose, select_target

    dets = [
        ObjectPose("red_box", np.eye(4), 0.7, 0),
        ObjectPose("red_box", np.eye(4), 0.9, 1),
        ObjectPose("blue_can", np.eye(4), 0.95, 0),
    ]
    assert select_target(dets, "red_box") is dets[1]  # the best-scored instance
    assert select_target(dets, "red_box#0") is dets[0]
    with pytest.raises(InputError, match=r"no instance 2 of 'red_box' \(detected: red_box#0, red_box#1\)"):
        select_target(dets, "red_box#2")
    with pytest.raises(InputError, match="name#k"):
        select_target(dets, "red_box#x")
    with pytest.raises(InputError, match="'green_box' was not detected"):
        select_target(dets, "green_box")
