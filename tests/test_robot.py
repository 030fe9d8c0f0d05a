import numpy as np
import pytest

from pickplace.errors import InputError
from pickplace.robot import Robot, resolve_robot


@pytest.mark.parametrize("name,nq", [("ur5", 6), ("panda", 7)])
def test_example_robot_data_robots_load(name, nq):
    r = Robot(resolve_robot(name))
    assert r.nq == nq
    q = np.clip(np.zeros(nq), r.lower, r.upper)
    T = r.fk_tool(q)
    assert T.shape == (4, 4)
    np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-9)


def test_unknown_robot_is_input_error():
    with pytest.raises(InputError, match="unknown robot"):
        resolve_robot("ur55")


def test_tool_offset_moves_tcp_along_link_z():
    r0 = Robot(resolve_robot("ur5"))
    T_off = np.eye(4)
    T_off[2, 3] = 0.15
    r1 = Robot(resolve_robot("ur5"), T_link_tool=T_off)
    q = np.array([0.3, -1.2, 1.0, -0.5, 0.7, 0.1])
    T0, T1 = r0.fk_tool(q), r1.fk_tool(q)
    np.testing.assert_allclose(T1[:3, 3], T0[:3, 3] + 0.15 * T0[:3, 2], atol=1e-12)


def test_self_collision_detected():
    r = Robot(resolve_robot("ur5"))
    # elbow folded back fully: forearm into upper arm
    q = np.array([0.0, -1.57, 3.14, 0.0, 0.0, 0.0])
    assert r.in_collision(q)
    assert not r.in_collision(np.array([0.0, -1.57, 0.0, -1.57, 0.0, 0.0]))


def test_mbm_robot_locks_gripper_joints(data_dir):
    d = data_dir / "mbm" / "robots" / "ur5"
    r = Robot(resolve_robot(str(d / "ur5.urdf")))
    assert r.joint_names == [
        "shoulder_pan_joint",
        "shoulder_lift_joint",
        "elbow_joint",
        "wrist_1_joint",
        "wrist_2_joint",
        "wrist_3_joint",
    ]
    assert r.srdf_disabled, "the SRDF beside the URDF must be used"
