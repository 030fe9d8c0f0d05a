"""The control laws on a toy plant: a velocity-controlled integrator x' = u + bias."""

import numpy as np
import pytest

from pickplace.errors import InputError
from pickplace.servo.laws import ControlLaw, Gains, default_gains, parse_gains

DT = 0.05


def _run(law, bias=0.0, target=1.0, steps=200, back_off=None):
    x, xs = 0.0, []
    for _ in range(steps):
        u = law.update([target - x])[0]
        if back_off is not None:
            law.back_off(back_off)
        x += DT * (u + bias)
        xs.append(x)
    return np.array(xs)


def _law(kind, gains, u_max=np.inf, anti_windup=True):
    return ControlLaw(kind, gains, DT, groups=(1,), u_max=(u_max,), anti_windup=anti_windup)


def test_p_converges_without_disturbance():
    xs = _run(_law("p", Gains(4.0)))
    assert abs(xs[-1] - 1.0) < 1e-6
    assert xs.max() <= 1.0 + 1e-12  # no overshoot on an integrator plant with kp * dt < 1


def test_p_keeps_an_offset_under_a_constant_bias_that_pi_removes():
    bias = -0.2  # m/s the plant loses on every command
    xp = _run(_law("p", Gains(4.0)), bias)
    # P's steady state: kp * e = -bias
    assert xp[-1] == pytest.approx(1.0 - 0.2 / 4.0, abs=1e-4)
    xpi = _run(_law("pi", Gains(4.0, 2.0)), bias, steps=400)
    assert abs(xpi[-1] - 1.0) < 1e-3


def test_anti_windup_limits_overshoot_under_saturation():
    g = Gains(2.0, 4.0)
    with_aw = _run(_law("pi", g, u_max=0.5), target=5.0, steps=600)
    without = _run(_law("pi", g, u_max=0.5, anti_windup=False), target=5.0, steps=600)
    over_aw, over_no = with_aw.max() - 5.0, without.max() - 5.0
    assert over_no > 1.0  # the integrator wound up during the 10 s of saturation
    assert over_aw < 0.1 * over_no
    assert abs(with_aw[-1] - 5.0) < 1e-3


def test_back_off_freezes_the_integral():
    law = _law("pi", Gains(1.0, 1.0))
    law.update([1.0])
    law.back_off(0.5)
    assert law.integral[0] == 0.0
    law.update([1.0])
    assert law.integral[0] == pytest.approx(DT)


def test_pid_derivative_damps_a_lagging_plant():
    # second-order plant: the command sets an acceleration-limited velocity (first-order lag)
    def run(law):
        x = v = 0.0
        xs = []
        for _ in range(400):
            u = law.update([1.0 - x])[0]
            v += DT / 0.3 * (u - v)
            x += DT * v
            xs.append(x)
        return np.array(xs)

    over_pi = run(_law("pi", Gains(6.0, 1.0))).max() - 1
    over_pid = run(_law("pid", Gains(6.0, 1.0, 1.0), anti_windup=False)).max() - 1
    assert over_pid < over_pi


def test_saturation_keeps_the_direction_per_group():
    law = ControlLaw("p", Gains(10.0), DT, groups=(3, 3), u_max=(0.5, 1.0))
    u = law.update([1.0, 1.0, 0.0, 0.01, 0.0, 0.0])
    assert np.linalg.norm(u[:3]) == pytest.approx(0.5)
    assert u[0] == pytest.approx(u[1])
    assert u[3] == pytest.approx(0.1)  # the angular group is not limited
    assert law.saturated


def test_parse_gains():
    assert parse_gains("", "pi") == default_gains("pi")
    assert parse_gains("kp=3, ki=0.5", "pi") == Gains(3.0, 0.5, 0.0)
    assert parse_gains("kd=0.1", "pid").kd == 0.1


@pytest.mark.parametrize(
    "text,law,match",
    [
        ("kp=fast", "p", "kp must be a number"),
        ("kq=1", "p", "expected kp="),
        ("kp=-1", "p", ">= 0"),
        ("kp=0", "p", "kp must be positive"),
        ("ki=1", "p", "not used by the P law"),
        ("kp=nan", "p", "finite"),
    ],
)
def test_parse_gains_rejects(text, law, match):
    with pytest.raises(InputError, match=match) as e:
        parse_gains(text, law)
    assert "`gains`" in str(e.value) and "\n" not in str(e.value)


def test_unknown_law():
    with pytest.raises(InputError, match="`law` 'pd'"):
        ControlLaw("pd", Gains(), DT)
