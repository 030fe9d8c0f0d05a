"""Pose conventions: each one against an independent formula, round trips both ways to 1e-12, the cheap
checks, and the motion-consistency check that finds a wrongly stated convention (numbers only, no
images: the board poses are made from a known hand-eye transform)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from pickplace.calibration.pose_conventions import (
    ALIASES,
    CANONICAL,
    CONVENTIONS,
    best_convention,
    check_convention_fit,
    check_pose_values,
    format_pose,
    get_convention,
    motion_consistency,
    parse_pose,
)
from pickplace.errors import InputError
from pickplace.geometry import invert, make_T


def Rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def random_T(rng, scale=0.8):
    return make_T(
        Rotation.random(random_state=int(rng.integers(1 << 30))).as_matrix(), rng.uniform(-1, 1, 3) * scale
    )


def test_every_convention_is_named_and_the_canonical_one_exists():
    rots = {"quat_xyzw", "quat_wxyz", "rotvec", "abc_deg", "rpy", "rpy_deg", "matrix"}
    assert {c.rotation for c in CONVENTIONS.values()} == rots
    assert {c.unit for c in CONVENTIONS.values()} == {"m", "mm"}
    assert len(CONVENTIONS) == 14 and CANONICAL == "m_quat_xyzw"
    assert get_convention(CANONICAL).columns == ("x", "y", "z", "qx", "qy", "qz", "qw")
    assert get_convention("KUKA").name == "mm_abc_deg" and get_convention("ur").name == "m_rotvec"
    assert get_convention("abb").name == "mm_quat_wxyz" and set(ALIASES) == {"ur", "kuka", "abb", "ros"}
    assert get_convention("m_matrix").width == 16
    with pytest.raises(InputError, match="unknown — use one of m_quat_xyzw"):
        get_convention("m_quat")


def test_conventions_against_independent_formulas():
    p_m = np.array([0.4, -0.25, 0.6])
    p_mm = 1000 * p_m
    A, B, C = 30.0, -20.0, 75.0
    R_abc = Rz(np.radians(A)) @ Ry(np.radians(B)) @ Rx(np.radians(C))  # KUKA: intrinsic Z-Y'-X''
    np.testing.assert_allclose(parse_pose([*p_mm, A, B, C], "kuka"), make_T(R_abc, p_m), atol=1e-14)
    # roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll); the same rotation as A, B, C in reverse order
    r, p, y = 0.3, -0.5, 1.2
    R_rpy = Rz(y) @ Ry(p) @ Rx(r)
    np.testing.assert_allclose(parse_pose([*p_m, r, p, y], "m_rpy"), make_T(R_rpy, p_m), atol=1e-14)
    np.testing.assert_allclose(
        parse_pose([*p_mm, C, B, A], "mm_rpy_deg"), parse_pose([*p_mm, A, B, C], "mm_abc_deg"), atol=1e-14
    )
    # UR rotation vector: axis * angle (Rodrigues)
    axis, ang = np.array([1.0, 2.0, -2.0]) / 3.0, 0.9
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    R_rod = np.eye(3) + np.sin(ang) * K + (1 - np.cos(ang)) * K @ K
    np.testing.assert_allclose(parse_pose([*p_m, *(axis * ang)], "ur"), make_T(R_rod, p_m), atol=1e-14)
    # quaternions: (w, x, y, z) = (cos a/2, sin a/2 * axis); ABB's q1..q4 = w, x, y, z
    w, v = np.cos(ang / 2), np.sin(ang / 2) * axis
    np.testing.assert_allclose(parse_pose([*p_mm, w, *v], "abb"), make_T(R_rod, p_m), atol=1e-14)
    np.testing.assert_allclose(parse_pose([*p_m, *v, w], "m_quat_xyzw"), make_T(R_rod, p_m), atol=1e-14)
    # a 4x4 row by row, position in the unit
    T = make_T(R_rod, p_mm)
    np.testing.assert_allclose(parse_pose(T.reshape(16), "mm_matrix"), make_T(R_rod, p_m), atol=1e-14)


@pytest.mark.parametrize("name", list(CONVENTIONS))
def test_round_trips_to_1e_12(name):
    rng = np.random.default_rng(7)
    conv = get_convention(name)
    for _ in range(50):
        T = random_T(rng)
        v = format_pose(T, conv)
        assert v.shape == (conv.width,)
        np.testing.assert_allclose(parse_pose(v, conv), T, rtol=0, atol=1e-12)
        v2 = format_pose(parse_pose(v, conv), conv)  # numbers -> T -> numbers (canonical ranges)
        np.testing.assert_allclose(v2, v, rtol=0, atol=1e-12 * max(1.0, np.abs(v).max()))
    if conv.rotation.startswith("quat"):
        q = format_pose(random_T(rng), conv)[3:]
        assert (q[-1] if conv.rotation == "quat_xyzw" else q[0]) >= 0  # w >= 0


def test_parse_refuses_bad_numbers():
    with pytest.raises(InputError, match="6 numbers, the pose convention m_quat_xyzw has 7"):
        parse_pose([0, 0, 0, 0, 0, 0], "m_quat_xyzw")
    with pytest.raises(InputError, match="quaternion norm 2 is not 1"):
        parse_pose([0, 0, 0, 0, 0, 0, 2], "m_quat_xyzw")
    with pytest.raises(InputError, match="not a rotation"):
        parse_pose(np.diag([1.0, 1.0, 1.01, 1.0]).reshape(16), "m_matrix")
    with pytest.raises(InputError, match="finite"):
        parse_pose([0, 0, np.nan, 0, 0, 0], "m_rotvec")


def test_cheap_checks_name_the_convention_that_fits():
    rng = np.random.default_rng(1)
    T = [random_T(rng) for _ in range(5)]
    V_deg = np.stack([format_pose(t, "m_rpy_deg") for t in T])
    V_deg[0, 3] = 120.0  # degrees somewhere
    with pytest.raises(InputError, match="degrees\\? m_rpy_deg fits"):
        check_pose_values(V_deg, "m_rpy")
    V_m = np.stack([format_pose(t, "m_quat_xyzw") for t in T])
    V_m[:, :3] = rng.uniform(-1.0, 1.0, (5, 3))
    with pytest.raises(InputError, match="metres\\? m_quat_xyzw fits"):
        check_pose_values(V_m, "mm_quat_xyzw")
    V_mm = V_m.copy()
    V_mm[:, :3] = 300.0 + 100 * V_m[:, :3]
    with pytest.raises(InputError, match="millimetres\\? mm_quat_xyzw fits"):
        check_pose_values(V_mm, "m_quat_xyzw")
    check_pose_values(V_mm, "mm_quat_xyzw")
    check_pose_values(V_m, "m_quat_xyzw")


def synthetic(n=8, seed=0, noise_deg=0.0, noise_m=0.0):
    """Tool poses (a wide spread) and the board poses a fixed camera sees (eye-to-hand), T_cam_board =
    T_base_cam^-1 T_base_tool T_tool_board, with optional noise on the board poses."""
    rng = np.random.default_rng(seed)
    T_base_cam = make_T(Rotation.from_euler("xyz", [2.0, 0.3, -1.0]).as_matrix(), [1.2, 0.3, 0.9])
    T_tool_board = make_T(Rotation.from_euler("xyz", [0.1, -0.2, 0.4]).as_matrix(), [0.02, 0.01, 0.06])
    T_bt, T_cb = [], []
    for _ in range(n):
        R = Rotation.from_rotvec(rng.normal(0, 0.5, 3)).as_matrix() @ Rx(np.pi)
        T = make_T(R, [rng.uniform(0.3, 0.6), rng.uniform(-0.3, 0.3), rng.uniform(0.2, 0.5)])
        Tc = invert(T_base_cam) @ T @ T_tool_board
        dR = Rotation.from_rotvec(rng.normal(0, np.radians(noise_deg) + 1e-16, 3)).as_matrix()
        Tc = make_T(dR @ Tc[:3, :3], Tc[:3, 3] + rng.normal(0, noise_m + 1e-16, 3))
        T_bt.append(T)
        T_cb.append(Tc)
    return np.stack(T_bt), np.stack(T_cb)


def test_motion_invariants_match_for_the_right_poses_only():
    T_bt, T_cb = synthetic()
    rot, pitch = motion_consistency(T_bt, T_cb)
    assert rot < 1e-9 and pitch < 1e-9
    # eye-in-hand: the board fixed, the camera on the tool: B = T_cam_board_i T_cam_board_j^-1
    T_tool_cam = make_T(Rotation.from_euler("xyz", [0.5, 0.2, 0.1]).as_matrix(), [0.05, 0.0, 0.08])
    T_base_board = make_T(np.eye(3), [0.5, 0.1, 0.0])
    T_cb_eih = np.stack([invert(T @ T_tool_cam) @ T_base_board for T in T_bt])
    assert max(motion_consistency(T_bt, T_cb_eih, "eye_in_hand")) < 1e-9
    # B_ij and T_cb_i T_cb_j^-1 are conjugate to each other's inverse: same angle and pitch, so the
    # check holds for both setups
    assert max(motion_consistency(T_bt, T_cb_eih, "eye_to_hand")) < 1e-9
    T_wrong = T_bt.copy()
    T_wrong[:, :3, 3] *= 1000  # positions in mm read as m
    assert motion_consistency(T_wrong, T_cb)[1] > 100


@pytest.mark.parametrize(
    "truth, stated",
    [
        ("m_rpy", "m_rpy_deg"),  # radians written, degrees stated
        ("m_rpy_deg", "m_rpy"),  # degrees written, radians stated
        ("m_quat_xyzw", "m_quat_wxyz"),
        ("mm_quat_wxyz", "mm_quat_xyzw"),
        ("mm_abc_deg", "mm_rpy_deg"),  # A, B, C order taken for roll, pitch, yaw
        ("mm_rpy_deg", "mm_abc_deg"),
        ("mm_quat_xyzw", "m_quat_xyzw"),  # millimetres written, metres stated
        ("m_rotvec", "mm_rotvec"),
        ("m_matrix", "mm_matrix"),
    ],
)
def test_wrong_convention_refused_naming_the_one_that_fits(truth, stated):
    T_bt, T_cb = synthetic(noise_deg=0.05, noise_m=0.0005)
    V = np.stack([format_pose(T, truth) for T in T_bt])
    assert best_convention(V, stated, T_cb)[0].name == truth
    with pytest.raises(
        InputError, match=f"stated pose convention {stated} .* but pose convention {truth} fits"
    ):
        check_convention_fit(V, stated, T_cb, "samples.csv")
    fits = check_convention_fit(V, truth, T_cb, "samples.csv")  # the right one passes
    assert fits[0].name == truth and fits[0].cost < 0.2


def test_noisy_right_convention_is_not_refused():
    T_bt, T_cb = synthetic(n=10, seed=4, noise_deg=0.3, noise_m=0.003)
    for name in ("mm_abc_deg", "m_quat_xyzw", "m_rotvec"):
        V = np.stack([format_pose(T, name) for T in T_bt])
        check_convention_fit(V, name, T_cb)
