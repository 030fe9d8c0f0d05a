"""The checker's batched forward kinematics (``CollisionChecker.joint_frames``) equals Pinocchio's.

Every sphere test of the fast checker stands on these frames; here they are compared with
``pin.forwardKinematics`` joint by joint, on the shipped arms (aligned revolute joints about x, y
and z) and on a small URDF with the joint kinds the arms lack (revolute about a negative or an
oblique axis, prismatic along a frame axis and an oblique one).
"""

import numpy as np
import pinocchio as pin
import pytest

from pickplace.planning.collision import CollisionChecker
from pickplace.robot import Robot, resolve_robot

TOL = 1e-9

ODD_URDF = """<?xml version="1.0"?>
<robot name="odd">
  <link name="base_link"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0 0 0.15"/>
    <geometry><cylinder radius="0.04" length="0.3"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.1 0 0"/>
    <geometry><box size="0.2 0.05 0.05"/></geometry></collision></link>
  <link name="l3"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="l4"><collision><origin xyz="0 0.05 0" rpy="0.3 0 0"/>
    <geometry><box size="0.05 0.1 0.05"/></geometry></collision></link>
  <link name="l5"><collision><origin xyz="0 0 0.05"/>
    <geometry><cylinder radius="0.02" length="0.1"/></geometry></collision></link>
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 -1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.02 0.3" rpy="0.2 -0.4 0.7"/>
    <axis xyz="0.6 0 0.8"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="0.2 0 0" rpy="0 0.5 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.2" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="j4" type="prismatic"><parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.05" rpy="-0.3 0 1.1"/>
    <axis xyz="0 0.6 0.8"/><limit lower="-0.2" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/>
    <origin xyz="0 0.1 0" rpy="0.9 0.1 -0.2"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="flange" type="fixed"><parent link="l5"/><child link="tool0"/><origin xyz="0 0 0.1"/></joint>
</robot>
"""


def _configurations(robot: Robot, seed: int) -> np.ndarray:
    """Random states within the limits, and beyond them (kinematics is defined there too)."""
    rng = np.random.default_rng(seed)
    inside = np.array([robot.random_q(rng) for _ in range(100)])
    span = robot.upper - robot.lower
    outside = rng.uniform(robot.lower - span, robot.upper + span, size=(30, robot.nq))
    return np.vstack([inside, outside, np.zeros(robot.nq)])


def _compare_with_pinocchio(robot: Robot, Q: np.ndarray) -> None:
    ch = CollisionChecker(robot)
    m = robot.model
    data = m.createData()
    R, p = ch.joint_frames(Q)
    nj = m.njoints
    assert R.shape == (len(Q), nj, 3, 3) and p.shape == (len(Q), nj, 3)
    C = ch.sphere_centers(Q)
    assert C.shape == (len(Q), len(ch.s_radius), 3) and len(ch.s_radius) > 0
    for n, q in enumerate(Q):
        pin.forwardKinematics(m, data, q)
        for j in range(nj):
            np.testing.assert_allclose(
                R[n, j], data.oMi[j].rotation, atol=TOL, rtol=0, err_msg=f"q {n} joint {j}"
            )
            np.testing.assert_allclose(
                p[n, j], data.oMi[j].translation, atol=TOL, rtol=0, err_msg=f"q {n} joint {j}"
            )
        # each sphere centre rides on its joint's frame (the centres are stored in that frame)
        oM = np.stack([data.oMi[int(j)].homogeneous for j in ch.s_joint])
        want = np.einsum("sij,sj->si", oM[:, :3, :3], ch.s_center) + oM[:, :3, 3]
        np.testing.assert_allclose(C[n], want, atol=TOL, rtol=0, err_msg=f"q {n} sphere centres")
    # the tool link's pose (Robot.fk, what the rest of the code uses) hangs off these joint frames
    fid = m.getFrameId(robot.tool_link)
    assert fid < m.nframes
    fr = m.frames[fid]
    T_link = robot.fk(Q[0], robot.tool_link)
    np.testing.assert_allclose(
        T_link[:3, 3], R[0, fr.parentJoint] @ fr.placement.translation + p[0, fr.parentJoint], atol=TOL
    )
    np.testing.assert_allclose(T_link[:3, :3], R[0, fr.parentJoint] @ fr.placement.rotation, atol=TOL)


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_batched_fk_equals_pinocchio(name):
    robot = Robot(resolve_robot(name))
    _compare_with_pinocchio(robot, _configurations(robot, seed=len(name)))


def test_batched_fk_equals_pinocchio_for_every_joint_kind(tmp_path):
    path = tmp_path / "odd.urdf"
    path.write_text(ODD_URDF)
    robot = Robot(resolve_robot(str(path)))
    kinds = [robot.model.joints[j].shortname() for j in range(1, robot.model.njoints)]
    assert kinds == [
        "JointModelRevoluteUnaligned",  # about -z
        "JointModelRevoluteUnaligned",
        "JointModelPX",
        "JointModelPrismaticUnaligned",
        "JointModelRX",
    ]
    _compare_with_pinocchio(robot, _configurations(robot, seed=3))
