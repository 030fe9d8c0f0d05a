import numpy as np
import pytest

from pickplace.dh import LAB6R_DH, dh_fk, write_dh_urdf
from pickplace.robot import Robot, resolve_robot


def test_lab6r_urdf_matches_dh_table():
    robot = Robot(resolve_robot("lab6r"))
    assert robot.nq == 6
    rng = np.random.default_rng(42)
    for _ in range(200):
        q = robot.random_q(rng)
        T_urdf = robot.fk(q, "tool0")
        T_dh = dh_fk(LAB6R_DH, q)
        assert np.abs(T_urdf[:3, 3] - T_dh[:3, 3]).max() < 1e-9
        assert np.abs(T_urdf[:3, :3] - T_dh[:3, :3]).max() < 1e-9


def test_lab6r_dh_values_in_mm():
    # the paper's table: a = 36.5, 251.5, 125, 92, 0, 0 mm; d1 = 438, d6 = 152.8 mm
    assert [round(r.a * 1000, 1) for r in LAB6R_DH] == [36.5, 251.5, 125.0, 92.0, 0.0, 0.0]
    assert [round(r.d * 1000, 1) for r in LAB6R_DH] == [438.0, 0.0, 0.0, 0.0, 0.0, 152.8]
    assert [round(np.degrees(r.alpha)) for r in LAB6R_DH] == [-90, 0, 0, 90, -90, 0]
    assert [r.theta_offset for r in LAB6R_DH] == [0.0] * 6


# Flange poses worked out by hand from the table, T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); columns
# of R are the flange's x, y, z axes in the base frame.
#
# q = 0: every Rz is the identity. Row 1 moves to (a1, 0, d1) and Rx(-90) turns z1 into +y0 (y1 = -z0).
# Rows 2-4 only add a2 + a3 + a4 along x1 = x0, so x = 0.0365 + 0.2515 + 0.125 + 0.092 = 0.505,
# z = d1 = 0.438; Rx(+90) of row 4 undoes row 1's turn, Rx(-90) of row 5 makes it again: z5 = +y0,
# and d6 = 0.1528 runs along it: p = (0.505, 0.1528, 0.438), R = Rx(-90) = [[1,0,0],[0,0,1],[0,-1,0]].
#
# q2 = -90 deg: Rz(-90) about z1 = +y0 turns x2 into -y1 = +z0, so the arm points up: a2 + a3 + a4 =
# 0.4685 along +z0 from (0.0365, 0, 0.438), z4 = -y3 = -x0 after Rx(+90), then Rx(-90): x5 = +z0,
# y5 = -z4 = +x0, z5 = +y0; d6 along +y0: p = (0.0365, 0.1528, 0.9065), R = [[0,1,0],[0,0,1],[1,0,0]].
#
# q5 = +90 deg: frame 4 is the base's orientation at (0.505, 0, 0.438); Rz(90) then Rx(-90) give
# x6 = +y0, y6 = -z0, z6 = -x0, and d6 along -x0: p = (0.505 - 0.1528, 0, 0.438) = (0.3522, 0, 0.438).
FLANGE_BY_HAND = [
    ([0, 0, 0, 0, 0, 0], [[1, 0, 0], [0, 0, 1], [0, -1, 0]], [0.505, 0.1528, 0.438]),
    ([0, -90, 0, 0, 0, 0], [[0, 1, 0], [0, 0, 1], [1, 0, 0]], [0.0365, 0.1528, 0.9065]),
    ([0, 0, 0, 0, 90, 0], [[0, 0, -1], [1, 0, 0], [0, -1, 0]], [0.3522, 0.0, 0.438]),
]


@pytest.mark.parametrize("q_deg,R,p", FLANGE_BY_HAND, ids=["zero", "q2=-90", "q5=+90"])
def test_lab6r_flange_pose_by_hand(q_deg, R, p):
    T = dh_fk(LAB6R_DH, np.radians(q_deg))
    np.testing.assert_allclose(T[:3, :3], R, atol=1e-12)
    np.testing.assert_allclose(T[:3, 3], p, atol=1e-12)
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
    # the shipped URDF (joint origins in Pinocchio, not dh_fk) lands on the same pose
    T_urdf = Robot(resolve_robot("lab6r")).fk(np.radians(q_deg), "tool0")
    np.testing.assert_allclose(T_urdf[:3, :3], R, atol=1e-9)
    np.testing.assert_allclose(T_urdf[:3, 3], p, atol=1e-9)


def _urdf_contents(path) -> list[tuple[str, object]]:
    """The kinematics and collision model of a URDF as (what, value) rows: joints with their origins,
    axes and limits, links with their collision shapes and placements."""
    import yourdfpy

    u = yourdfpy.URDF.load(
        str(path),
        build_scene_graph=False,
        build_collision_scene_graph=False,
        load_meshes=False,
        load_collision_meshes=False,
    )
    rows: list[tuple[str, object]] = [("robot", u.robot.name)]
    for j in u.robot.joints:
        rows += [(f"joint {j.name}", (j.type, j.parent, j.child)), (f"joint {j.name} origin", j.origin)]
        if j.axis is not None:
            rows.append((f"joint {j.name} axis", j.axis))
        if j.limit is not None:
            lim = j.limit
            rows.append((f"joint {j.name} limit", np.array([lim.lower, lim.upper, lim.velocity, lim.effort])))
    for link in u.robot.links:
        rows.append((f"link {link.name}", len(link.collisions)))
        for c in link.collisions:
            g = c.geometry
            shape = (
                ("cylinder", np.array([g.cylinder.radius, g.cylinder.length]))
                if g.cylinder is not None
                else ("box", np.asarray(g.box.size))
                if g.box is not None
                else ("sphere", np.array([g.sphere.radius]))
            )
            rows += [(f"collision {c.name} {shape[0]}", shape[1]), (f"collision {c.name} origin", c.origin)]
    return rows


def test_shipped_lab6r_urdf_is_the_dh_table_written_out(tmp_path):
    from importlib import resources

    shipped = resources.files("pickplace.robots") / "lab6r" / "lab6r.urdf"
    made = write_dh_urdf(tmp_path / "lab6r.urdf", LAB6R_DH, name="lab6r")
    a, b = _urdf_contents(made), _urdf_contents(shipped)
    assert [k for k, _ in a] == [k for k, _ in b]  # same joints, links and collision shapes, in order
    for (what, va), (_, vb) in zip(a, b, strict=True):
        if isinstance(va, np.ndarray):
            np.testing.assert_allclose(va, vb, atol=1e-12, err_msg=what)
        else:
            assert va == vb, what
    # and byte for byte: the shipped file is regenerated, never edited by hand
    assert made.read_text() == shipped.read_text(), (
        "robots/lab6r/lab6r.urdf differs from write_dh_urdf(..., LAB6R_DH, name='lab6r'): regenerate it"
    )
