import numpy as np
import pytest

from pickplace import geometry as g


def test_invert_and_compose():
    rng = np.random.default_rng(0)
    for _ in range(20):
        T = g.make_T(g.rotvec_to_R(rng.normal(size=3)), rng.normal(size=3))
        np.testing.assert_allclose(T @ g.invert(T), np.eye(4), atol=1e-12)


def test_rpy_matches_urdf_convention():
    r, p, y = 0.3, -0.2, 1.1
    Rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    Ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    Rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    np.testing.assert_allclose(g.rpy_to_R([r, p, y]), Rz @ Ry @ Rx, atol=1e-12)
    np.testing.assert_allclose(g.R_to_rpy(Rz @ Ry @ Rx), [r, p, y], atol=1e-12)


def test_quat_xyzw():
    # 90 deg about z
    R = g.quat_xyzw_to_R([0, 0, np.sqrt(0.5), np.sqrt(0.5)])
    np.testing.assert_allclose(R @ [1, 0, 0], [0, 1, 0], atol=1e-12)


def test_rigid_register_recovers_transform_and_never_reflects():
    rng = np.random.default_rng(1)
    T = g.make_T(g.rotvec_to_R([0.4, -1.0, 2.0]), [0.1, -0.5, 1.2])
    src = rng.normal(size=(30, 3))
    dst = g.transform_points(T, src)
    np.testing.assert_allclose(g.rigid_register(src, dst), T, atol=1e-10)
    # a mirrored point set must still give a proper rotation
    mirrored = dst * np.array([1, 1, -1])
    Tm = g.rigid_register(src, mirrored)
    assert np.linalg.det(Tm[:3, :3]) == pytest.approx(1.0)


def test_look_at_optical_frame():
    T = g.look_at([1, 0, 1], [0, 0, 0])
    z = T[:3, 2]
    np.testing.assert_allclose(z, -np.array([1, 0, 1]) / np.sqrt(2), atol=1e-12)
    assert T[2, 1] < 0  # image y (down) points down in the world


def test_rotation_error_deg():
    T1 = np.eye(4)
    T2 = g.make_T(g.rotvec_to_R([0, 0, np.radians(3.0)]))
    assert g.rotation_error_deg(T1, T2) == pytest.approx(3.0)
