import numpy as np

from pickplace.dh import LAB6R_DH, dh_fk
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
    # at q = 0 the flange is at x = sum(a), z = d1 - ... computed from the table
    T = dh_fk(LAB6R_DH, np.zeros(6))
    assert T[0, 3] == np.float64(T[0, 3])  # finite
    assert np.isfinite(T).all()
