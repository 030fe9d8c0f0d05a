"""collect --bag: sessions and pose pairs from ROS recordings written with rosbags' own writers.

A simulated session (8 poses, 384x216 to keep the board detection cheap, ground truth) is played as a
recording: the arm stops 0.8 s at each pose and moves 0.5 s (linearly in joint space) to the next;
joint states at another rate than the images, named in another order with a gripper joint added; the
left camera as a raw rgb8 ``sensor_msgs/Image`` and the right one as PNG ``CompressedImage`` (ROS 2
mcap, velocities and tf recorded too), or the other way round (ROS 1 bag, raw bgr8, no velocities);
one right frame dropped. The session read back gives the same hand-eye as the original.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from pickplace.calibration.bag import (
    BagOptions,
    bag_topics,
    decode_image,
    plan_bag_samples,
    still_periods,
)
from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye, observations_from_session
from pickplace.calibration.pose_import import calibrate_from_pose_pairs, read_pose_pairs
from pickplace.calibration.session import CaptureSession, read_session, write_session
from pickplace.calibration.tf import TfBuffer
from pickplace.camera import Camera, StereoRig
from pickplace.cli import main
from pickplace.errors import InputError
from pickplace.geometry import invert, make_T, rotation_error_deg, rpy_to_R, translation_error
from pickplace.io import read_yaml

STOP, MOVE, T0 = 0.8, 0.5, 1000.0
T_FLANGE_TOOL = make_T(rpy_to_R([0.0, 0.0, 0.3]), [0.0, 0.0, 0.05])
T_WORLD_BASE = make_T(rpy_to_R([0.0, 0.0, 1.2]), [0.4, -0.2, 0.8])


def rig_from_truth(gt) -> StereoRig:
    def cam(c):
        return Camera(np.array(c["K"], float), np.array(c["D"], float), tuple(c["image_size"]))

    return StereoRig(
        cam(gt["left"]), cam(gt["right"]), np.array(gt["R"], float), np.array(gt["T"], float).reshape(3)
    )


class BagWriter:
    """rosbags' ROS 1 or ROS 2 writer with a typestore; messages sorted by receive time on close."""

    def __init__(self, path, kind: str):
        from rosbags.typesys import Stores, get_typestore

        self.ros1 = kind == "ros1"
        self.ts = get_typestore(Stores.ROS1_NOETIC if self.ros1 else Stores.ROS2_HUMBLE)
        self.path, self.kind, self.events, self._png = path, kind, [], {}

    def header(self, t: float, frame: str = ""):
        T = self.ts.types
        sec, ns = divmod(round(t * 1e9), 10**9)
        stamp = T["builtin_interfaces/msg/Time"](sec=sec, nanosec=ns)
        if self.ros1:
            return T["std_msgs/msg/Header"](seq=0, stamp=stamp, frame_id=frame)
        return T["std_msgs/msg/Header"](stamp=stamp, frame_id=frame)

    def msg(self, msgtype: str, **kw):
        return self.ts.types[msgtype](**kw)

    def add(self, topic: str, msgtype: str, msg, t_receive: float) -> None:
        self.events.append((t_receive, topic, msgtype, msg))

    def close(self) -> None:
        if self.ros1:
            from rosbags.rosbag1 import Writer

            w = Writer(self.path)
        else:
            from rosbags.rosbag2 import StoragePlugin, Writer

            plugin = StoragePlugin.MCAP if self.kind == "mcap" else StoragePlugin.SQLITE3
            w = Writer(self.path, version=9, storage_plugin=plugin)
        conns = {}
        with w:
            for t, topic, msgtype, msg in sorted(self.events, key=lambda e: e[0]):
                if topic not in conns:
                    conns[topic] = w.add_connection(topic, msgtype, typestore=self.ts)
                data = (
                    self.ts.serialize_ros1(msg, msgtype) if self.ros1 else self.ts.serialize_cdr(msg, msgtype)
                )
                w.write(conns[topic], round(t * 1e9), data)

    # ------------------------------------------------------------------------------ message helpers
    def image(self, img, t, encoding):
        if encoding == "rgb8":
            data = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
        elif encoding == "mono8":
            data = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY) if img.ndim == 3 else img
        else:
            data = img
        h, w = data.shape[:2]
        ch = 1 if data.ndim == 2 else data.shape[2]
        kw = dict(height=h, width=w, encoding=encoding, is_bigendian=0, step=w * ch)
        return self.msg(
            "sensor_msgs/msg/Image", header=self.header(t, "cam"), data=data.reshape(-1).copy(), **kw
        )

    def compressed(self, img, t):
        if id(img) not in self._png:  # the played images repeat: encode each once
            ok, buf = cv2.imencode(".png", img)
            assert ok
            self._png[id(img)] = buf
        buf = self._png[id(img)]
        return self.msg(
            "sensor_msgs/msg/CompressedImage",
            header=self.header(t, "cam"),
            format="png",
            data=buf.reshape(-1),
        )

    def joints(self, t, names, q, v=None):
        return self.msg(
            "sensor_msgs/msg/JointState",
            header=self.header(t),
            name=list(names),
            position=np.asarray(q, float),
            velocity=np.asarray([] if v is None else v, float),
            effort=np.zeros(0),
        )

    def tf(self, t, items):
        from pickplace.geometry import R_to_quat_xyzw

        T = self.ts.types
        out = []
        for parent, child, M in items:
            q, p = R_to_quat_xyzw(M[:3, :3]), M[:3, 3]
            out.append(
                T["geometry_msgs/msg/TransformStamped"](
                    header=self.header(t, parent),
                    child_frame_id=child,
                    transform=T["geometry_msgs/msg/Transform"](
                        translation=T["geometry_msgs/msg/Vector3"](x=p[0], y=p[1], z=p[2]),
                        rotation=T["geometry_msgs/msg/Quaternion"](x=q[0], y=q[1], z=q[2], w=q[3]),
                    ),
                )
            )
        return self.msg("tf2_msgs/msg/TFMessage", transforms=out)


def q_at(t, Q):
    """Joints of the played timeline at time t: stop i, then a linear move to stop i+1."""
    P = STOP + MOVE
    i = int(np.clip(math.floor((t - T0) / P), 0, len(Q) - 1))
    s = t - T0 - i * P
    if s <= STOP or i == len(Q) - 1:
        return Q[i], np.zeros_like(Q[i]), i
    a = (s - STOP) / MOVE
    return (1 - a) * Q[i] + a * Q[i + 1], (Q[i + 1] - Q[i]) / MOVE, i


def play_session(
    sess_dir, wc, path, kind, *, image_hz, joint_hz, left_enc, right_enc, velocity, tf=False, drop_at=None
):
    """Write the session as a recording; returns the dropped right image's time (the one nearest
    ``drop_at``, default the middle of stop 2).
    """
    s = read_session(sess_dir)
    gt = read_yaml(sess_dir / "ground_truth.yaml")
    Q = np.array([smp.q for smp in s.samples])
    imgs = [(cv2.imread(str(smp.left_path)), cv2.imread(str(smp.right_path))) for smp in s.samples]
    names = list(wc.robot.joint_names)
    bag_names = [*reversed(names), "gripper_finger_joint"]
    perm = [names.index(n) for n in bag_names[:-1]]
    w = BagWriter(path, kind)
    t_end = T0 + len(Q) * (STOP + MOVE) - MOVE
    for k in range(int((t_end - T0) * joint_hz) + 1):
        t = T0 + 0.003 + k / joint_hz
        q, v, _ = q_at(t, Q)
        pos = [*q[perm], 0.02]
        vel = [*v[perm], 0.0] if velocity else None
        w.add("/joint_states", "sensor_msgs/msg/JointState", w.joints(t, bag_names, pos, vel), t + 0.004)
        if tf:
            T_base_flange = wc.robot.fk_tool(q) @ invert(T_FLANGE_TOOL)
            w.add(
                "/tf", "tf2_msgs/msg/TFMessage", w.tf(t, [("base_link", "flange", T_base_flange)]), t + 0.004
            )
    # the dropped frame: the right image nearest the middle of stop 2
    t_mid2 = T0 + 2 * (STOP + MOVE) + STOP / 2 if drop_at is None else drop_at
    n_img = int((t_end - T0) * image_hz) + 1
    t_imgs = [T0 + 0.011 + k / image_hz for k in range(n_img)]
    k_drop = int(np.argmin([abs(t - t_mid2) for t in t_imgs]))
    T_base_cam, T_tool_board = np.array(gt["T_base_cam"]), np.array(gt["T_tool_board"])
    for k, t in enumerate(t_imgs):
        q, _, i = q_at(t, Q)
        for side, enc, dt in (("left", left_enc, 0.0), ("right", right_enc, 0.002)):
            if side == "right" and k == k_drop:
                continue
            img = imgs[i][0 if side == "left" else 1]
            topic = f"/{side}/image_raw"
            if enc == "png":
                w.add(
                    topic + "/compressed",
                    "sensor_msgs/msg/CompressedImage",
                    w.compressed(img, t + dt),
                    t + 0.03,
                )
            else:
                w.add(topic, "sensor_msgs/msg/Image", w.image(img, t + dt, enc), t + 0.03)
        if tf:
            T_cam_marker = invert(T_base_cam) @ wc.robot.fk_tool(q) @ T_tool_board
            w.add(
                "/tf", "tf2_msgs/msg/TFMessage", w.tf(t, [("camera_link", "marker", T_cam_marker)]), t + 0.03
            )
    if tf:
        static = [
            ("world", "base_link", T_WORLD_BASE),
            ("world", "camera_link", T_WORLD_BASE @ T_base_cam),
            ("flange", "tool0", T_FLANGE_TOOL),
        ]
        w.add("/tf_static", "tf2_msgs/msg/TFMessage", w.tf(T0, static), T0)
    w.close()
    return t_imgs[k_drop] + 0.002


def topic(enc, side):
    return f"/{side}/image_raw" + ("/compressed" if enc == "png" else "")


@pytest.fixture(scope="module")
def sim(tmp_path_factory, ur5_table):
    from pickplace.sim.session import SessionSimOptions, simulate_calibration_session

    d = simulate_calibration_session(
        ur5_table, 8, 3, tmp_path_factory.mktemp("bag_sim") / "session", SessionSimOptions(image_scale=0.3)
    )
    gt = read_yaml(d / "ground_truth.yaml")
    rig = rig_from_truth(gt)
    return d, gt, rig, handeye(d, rig, ur5_table)


def handeye(session, rig, wc):
    m = wc.marker
    obs = observations_from_session(session, rig, (m.cols, m.rows), wc.robot.joint_names)
    return calibrate_handeye(obs, rig, wc, HandEyeOptions(leave_one_out=False))


def collect(bag, session, left, right, *extra):
    args = [
        "collect",
        "--bag",
        str(bag),
        "--session",
        str(session),
        "--left-topic",
        left,
        "--right-topic",
        right,
    ]
    return main([*args, *extra])


@pytest.fixture(scope="module")
def mcap_bag(tmp_path_factory, sim, ur5_table):
    """The session as a ROS 2 mcap recording with tf; returns the bag and its dropped frame's time."""
    bag = tmp_path_factory.mktemp("bag_mcap") / "rec_mcap"
    t_drop = play_session(
        sim[0],
        ur5_table,
        bag,
        "mcap",
        image_hz=8,
        joint_hz=40,
        left_enc="rgb8",
        right_enc="png",
        velocity=True,
        tf=True,
    )
    return bag, t_drop


def test_mcap_still_periods_same_handeye(tmp_path, sim, mcap_bag, ur5_table, capsys):
    d, gt, rig, ref = sim
    bag, t_drop = mcap_bag
    assert bag_topics(bag)["/right/image_raw/compressed"][0] == "sensor_msgs/msg/CompressedImage"
    out = tmp_path / "session"
    rc = collect(bag, out, topic("rgb8", "left"), topic("png", "right"), "--still-s", "0.5")
    cap = capsys.readouterr()
    assert rc == 0, cap
    assert "8 still period(s)" in cap.out and "appended 8 sample(s)" in cap.out
    assert f"dropped frame: left image at t = {t_drop - 0.002:.3f} s has no right image" in cap.err
    s, orig = read_session(out), read_session(d)
    assert len(s.samples) == 8
    for a, b in zip(s.samples, orig.samples, strict=True):
        np.testing.assert_allclose(a.q, b.q, atol=1e-12)  # still: joints exactly those of the stop
        np.testing.assert_array_equal(cv2.imread(str(a.left_path)), cv2.imread(str(b.left_path)))
        assert abs(a.t_left - a.t_right) <= 0.05
    r = handeye(out, rig, ur5_table)
    assert translation_error(r.T_base_cam, ref.T_base_cam) * 1000 < 1e-3
    assert rotation_error_deg(r.T_base_cam, ref.T_base_cam) < 1e-4
    assert translation_error(r.T_base_cam, np.array(gt["T_base_cam"])) * 1000 < 0.2

    # the easy_handeye route from the same recording: pose pairs from tf at the still periods
    pp = tmp_path / "pairs.csv"
    rc = main(
        [
            "collect", "--bag", str(bag), "--tf", "base_link:tool0", "--marker-tf", "/camera_link:marker",
            "--pose-pairs", str(pp), "--still-s", "0.5",
        ]
    )  # fmt: skip
    assert rc == 0, capsys.readouterr()
    A, B = read_pose_pairs(pp)
    assert len(A) == 8
    res = calibrate_from_pose_pairs(A, B)
    assert translation_error(res.T_base_cam, np.array(gt["T_base_cam"])) * 1000 < 1e-3
    assert rotation_error_deg(res.T_tool_board, np.array(gt["T_tool_board"])) < 1e-4


def test_ros1_every_frame_refuses_motion(tmp_path, sim, ur5_table, capsys):
    d, gt, rig, ref = sim
    bag = tmp_path / "rec.bag"
    # 2 images a second: 1-2 per stop (the board detection costs ~0.3 s an image); the dropped frame
    # falls in the move after stop 2
    t_drop = play_session(
        d, ur5_table, bag, "ros1", image_hz=2, joint_hz=25, left_enc="png", right_enc="bgr8", velocity=False,
        drop_at=T0 + 2 * (STOP + MOVE) + STOP + 0.1,
    )  # fmt: skip
    out = tmp_path / "session"
    rc = collect(bag, out, topic("png", "left"), topic("bgr8", "right"))
    cap = capsys.readouterr()
    assert rc == 1, cap  # frames taken while the arm moved are refused and named
    refused = [ln for ln in cap.out.splitlines() if ln.startswith("refused sample t = ")]
    assert refused and all("arm moving" in ln and "--max-motion-deg" in ln for ln in refused)
    assert f"dropped frame: left image at t = {t_drop - 0.002:.3f}" in cap.err
    s = read_session(out)
    # every kept sample lies inside a stop, at least max_skew from its ends, with that stop's joints
    orig = read_session(d)
    Q = np.array([smp.q for smp in orig.samples])
    P = STOP + MOVE
    stops = []
    for smp in s.samples:
        t = 0.5 * (smp.t_left + smp.t_right)
        i = int((t - T0) // P)
        assert t - T0 - i * P <= STOP + 0.05
        np.testing.assert_allclose(smp.q, Q[i], atol=math.radians(0.05))
        stops.append(i)
    assert sorted(set(stops)) == list(range(8)) and len(stops) > 8 and len(refused) >= 5
    # some stops appear twice: a re-weighted least-squares, the same answer within its noise (measured
    # 0.045 mm / 0.0035 deg from the original's, which is 0.057 mm / 0.0044 deg from the truth)
    r = handeye(out, rig, ur5_table)
    assert translation_error(r.T_base_cam, ref.T_base_cam) * 1000 < 0.1
    assert rotation_error_deg(r.T_base_cam, ref.T_base_cam) < 0.01
    assert translation_error(r.T_base_cam, np.array(gt["T_base_cam"])) * 1000 < 0.2


# ------------------------------------------------------------------------------------- error paths
def small_bag(path, kind, names=("shoulder_pan_joint",)):
    w = BagWriter(path, kind)
    img = np.zeros((8, 10, 3), np.uint8)
    for k in range(3):
        t = T0 + k * 0.1
        w.add("/joint_states", "sensor_msgs/msg/JointState", w.joints(t, names, np.zeros(len(names))), t)
        w.add("/left/image_raw", "sensor_msgs/msg/Image", w.image(img, t, "bgr8"), t)
        w.add("/right/image_raw", "sensor_msgs/msg/Image", w.image(img, t, "mono8"), t)
    w.close()
    return path


def test_bad_topic_lists_the_bags_topics(tmp_path, capsys):
    bag = small_bag(tmp_path / "b.db3.d", "db3")  # a ROS 2 sqlite3 bag folder
    s = tmp_path / "s"
    assert collect(bag, s, "/left/image_rect", "/right/image_raw") == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "no topic /left/image_rect (--left-topic)" in err
    assert (
        "/joint_states (sensor_msgs/msg/JointState, 3)" in err
        and "/right/image_raw (sensor_msgs/msg/Image" in err
    )
    assert collect(bag, s, "/joint_states", "/right/image_raw") == 2
    assert "expected sensor_msgs/Image or sensor_msgs/CompressedImage" in capsys.readouterr().err
    assert not s.exists()


def test_unknown_joint_names(tmp_path, capsys):
    bag = small_bag(tmp_path / "j.bag", "ros1", names=("j1", "j2", "j3", "j4", "j5", "j6"))
    assert collect(bag, tmp_path / "s", "/left/image_raw", "/right/image_raw") == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "topic /joint_states" in err and "missing shoulder_pan_joint, shoulder_lift_joint" in err
    assert "j1, j2" in err
    assert not (tmp_path / "s").exists()


@pytest.mark.parametrize("name", ["broken.bag", "broken.mcap", "broken.db3", "notes.txt", "missing.bag"])
def test_unreadable_file(tmp_path, name, capsys):
    p = tmp_path / name
    if name != "missing.bag":
        p.write_bytes(b"not a bag at all\n" * 20)
    assert collect(p, tmp_path / "s", "/l", "/r") == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(p) in err
    assert ("cannot read it as a ROS bag" in err) or ("bag not found" in err)


def test_decode_raw_encodings():
    from types import SimpleNamespace as NS

    rng = np.random.default_rng(0)
    bgr = rng.integers(0, 255, (6, 5, 3), dtype=np.uint8)

    def raw(enc, data, ch, bpp=1, step_pad=0, big=0):
        h, w = data.shape[:2]
        step = w * ch * bpp + step_pad
        buf = np.zeros((h, step), np.uint8)
        buf[:, : w * ch * bpp] = data.reshape(h, -1).view(np.uint8)
        return NS(height=h, width=w, encoding=enc, is_bigendian=big, step=step, data=buf.reshape(-1))

    t = "sensor_msgs/msg/Image"
    np.testing.assert_array_equal(decode_image(raw("bgr8", bgr, 3, step_pad=4), t), bgr)
    np.testing.assert_array_equal(decode_image(raw("rgb8", bgr[..., ::-1].copy(), 3), t), bgr)
    m16 = rng.integers(0, 4096, (6, 5)).astype("<u2")
    out = decode_image(raw("mono16", m16, 1, bpp=2), t)
    assert out.dtype == np.uint8 and out.max() == 255
    np.testing.assert_allclose(out, m16 * 255.0 / m16.max(), atol=0.51)
    big = decode_image(raw("mono16", m16.astype(">u2"), 1, bpp=2, big=1), t)
    np.testing.assert_array_equal(big, out)
    bayer = decode_image(raw("bayer_rggb8", bgr[..., 0].copy(), 1), t)
    assert bayer.shape == (6, 5, 3)
    with pytest.raises(InputError, match="encoding 'yuv422' is not supported"):
        decode_image(raw("yuv422", bgr[..., :2].copy(), 2), t)
    ok, png = cv2.imencode(".png", bgr)
    np.testing.assert_array_equal(
        decode_image(NS(format="png", data=png.reshape(-1)), "x/CompressedImage"), bgr
    )
    with pytest.raises(InputError, match="cannot decode"):
        decode_image(NS(format="jpeg", data=np.zeros(10, np.uint8)), "x/CompressedImage")


def test_still_periods():
    t = np.arange(0, 10, 0.1)
    x = np.where((t > 2) & (t < 3), t - 2, 0.0) + np.where(t >= 3, 1.0, 0.0)
    x[80] += 0.5  # a jump at t = 8 ends the second period
    p = still_periods(t, x[:, None], 1e-3, 1.0)
    assert p[0] == pytest.approx((0.0, 2.0)) and p[1] == pytest.approx((3.0, 7.9))
    assert still_periods(t, x[:, None], 1e-3, 2.5) == [pytest.approx((3.0, 7.9))]
    mv = np.zeros(len(t), bool)
    mv[10] = True
    assert still_periods(t, x[:, None], 1e-3, 0.5, mv)[0] == pytest.approx((0.0, 0.9))


# ------------------------------------------------------------------------------------------- tf
def test_tf_chain_interpolated_and_no_extrapolation():
    Rz = lambda a: rpy_to_R([0.0, 0.0, a])  # noqa: E731
    buf = TfBuffer()
    T_w_b = make_T(Rz(0.4), [1.0, 2.0, 0.0])
    buf.add("world", "/base_link", 0.0, T_w_b, static=True)
    buf.add("base_link", "link1", 10.0, make_T(Rz(0.0), [0.0, 0.0, 1.0]))
    buf.add("base_link", "link1", 11.0, make_T(Rz(math.pi / 2), [0.0, 0.0, 2.0]))
    T_l1_tool = make_T(rpy_to_R([0.3, 0.0, 0.0]), [0.1, 0.0, 0.0])
    buf.add("link1", "tool0", 0.0, T_l1_tool, static=True)
    buf.add("world", "camera", 0.0, make_T(Rz(-0.2), [0.0, -1.0, 1.5]), static=True)
    # halfway: 45 deg about z, z = 1.5; chained through base_link and link1 from another branch
    T_b_l1 = make_T(Rz(math.pi / 4), [0.0, 0.0, 1.5])
    want = invert(make_T(Rz(-0.2), [0.0, -1.0, 1.5])) @ T_w_b @ T_b_l1 @ T_l1_tool
    np.testing.assert_allclose(buf.lookup("camera", "tool0", 10.5), want, atol=1e-12)
    np.testing.assert_allclose(buf.lookup("tool0", "base_link", 10.5), invert(T_b_l1 @ T_l1_tool), atol=1e-12)
    np.testing.assert_allclose(buf.stamps("base_link", "tool0"), [10.0, 11.0])
    # within max_skew of the last sample: held; beyond: refused, naming the edge
    np.testing.assert_allclose(buf.lookup("base_link", "link1", 11.04, 0.05)[:3, 3], [0, 0, 2.0])
    with pytest.raises(InputError, match=r"base_link -> link1: t = 11.200 is after the last sample"):
        buf.lookup("camera", "tool0", 11.2, 0.05)
    assert "before the first" in buf.try_lookup("base_link", "tool0", 9.0, 0.05)
    with pytest.raises(
        InputError, match=r"frame 'flange' is not in the recording's tf tree \(frames: base_link"
    ):
        buf.lookup("base_link", "flange", 10.5)
    buf.add("other_root", "lonely", 0.0, np.eye(4), static=True)
    with pytest.raises(InputError, match="not connected"):
        buf.lookup("lonely", "tool0", 10.5)
    with pytest.raises(InputError, match="two parents"):
        buf.add("camera", "tool0", 10.0, np.eye(4))


def test_flags_refused_together(tmp_path, capsys):
    bag = tmp_path / "x.bag"
    assert main(["collect", "--bag", str(bag), "--session", "s", "--joints", "1,2,3,4,5,6"]) == 2
    assert "drop --joints" in capsys.readouterr().err
    assert main(["collect", "--bag", str(bag), "--session", "s", "--tf", "base_link:tool0"]) == 2
    assert "--left-topic and --right-topic" in capsys.readouterr().err
    assert main(["collect", "--bag", str(bag), "--tf", "a:b", "--pose-pairs", "p.csv"]) == 2
    assert "--marker-tf" in capsys.readouterr().err
    opts = BagOptions(max_skew=0.0)
    with pytest.raises(InputError, match="`max_skew` 0.0: must be positive"):
        plan_bag_samples(bag, ["a"], opts)


# ------------------------------------------------------------------------------- pose sessions from tf
def test_tf_pose_session_same_handeye(tmp_path, sim, mcap_bag, ur5_table, capsys):
    """--tf base_link:tool0: a pose session whose recorded poses (tf chained base_link -> flange ->
    tool0) are the FK of the stops, and whose hand-eye is the joint session's.
    """
    d, gt, rig, ref = sim
    bag, _ = mcap_bag
    out = tmp_path / "poses"
    left, right = topic("rgb8", "left"), topic("png", "right")
    rc = collect(bag, out, left, right, "--tf", "/base_link:tool0", "--still-s", "0.5")
    cap = capsys.readouterr()
    assert rc == 0, cap.out + cap.err
    assert "tf stamps of base_link -> tool0" in cap.out and "joint states" not in cap.out
    assert "8 still period(s)" in cap.out and "appended 8 sample(s)" in cap.out
    s, orig = read_session(out), read_session(d)
    assert s.pose_convention == "m_quat_xyzw" and not s.has_joints and s.tool_frame == "tool0"
    for a, b in zip(s.samples, orig.samples, strict=True):
        np.testing.assert_allclose(a.T_base_tool, ur5_table.robot.fk_tool(b.q), atol=1e-9)
    r = handeye(out, rig, ur5_table)
    assert translation_error(r.T_base_cam, ref.T_base_cam) * 1000 < 1e-3
    assert rotation_error_deg(r.T_base_cam, ref.T_base_cam) < 1e-4
    assert translation_error(r.T_base_cam, np.array(gt["T_base_cam"])) * 1000 < 0.2

    # --joints-topic given too: joints beside the poses, the joints those of the stops
    both = tmp_path / "both"
    rc = collect(bag, both, left, right, "--tf", "base_link:tool0", "--joints-topic", "/joint_states",
                 "--still-s", "0.5")  # fmt: skip
    cap = capsys.readouterr()
    assert rc == 0, cap.out + cap.err
    assert "joint states and 396 tf stamps of base_link -> tool0" in cap.out
    s2 = read_session(both)
    assert s2.has_poses and list(s2.joint_names) == list(ur5_table.robot.joint_names)
    for a, b in zip(s2.samples, orig.samples, strict=True):
        np.testing.assert_allclose(a.q, b.q, atol=1e-12)
        np.testing.assert_allclose(a.T_base_tool, ur5_table.robot.fk_tool(b.q), atol=1e-9)

    # refused up front, nothing written: a session of another kind, a frame the bag's tf does not have
    joint_sess = tmp_path / "joints"
    write_session(joint_sess, CaptureSession(8, 6, 0.03, "ur5", "tool0", tuple(ur5_table.robot.joint_names)))
    for sess, args, want in (
        (joint_sess, (), "the session records joints, the samples given are pose convention m_quat_xyzw"),
        (out, ("--joints-topic", "/joint_states"), "records no joints, the samples given have joints too"),
        (out, (), "no tf topic"),  # the ROS 1 test bag below has no tf: checked before anything
        (tmp_path / "new", (), "frame 'tool9' is not in the recording's tf tree (frames: base_link, "
         "camera_link, flange, marker, tool0, world)"),
    ):  # fmt: skip
        the_bag = small_bag(tmp_path / "no_tf.bag", "ros1") if want == "no tf topic" else bag
        tf = "base_link:tool9" if "tool9" in want else "base_link:tool0"
        rc = collect(the_bag, sess, left, right, "--tf", tf, *args)
        err = capsys.readouterr().err.strip()
        assert rc == 2 and len(err.splitlines()) == 1 and want in err, err
    assert len(read_session(out).samples) == 8 and not (tmp_path / "new").exists()
    assert len(read_session(joint_sess).samples) == 0


def test_tf_plan_refuses_motion_and_extrapolation(tmp_path, sim, mcap_bag, ur5_table):
    """Every pair (no --still-s): those taken while the tool moves are refused by the tf motion check,
    the others lie in a stop with its pose; joints and poses read together agree; a lookup past the
    tf samples is refused, named by its time.
    """
    d, gt, rig, ref = sim
    bag, _ = mcap_bag
    opt = BagOptions(left_topic=topic("rgb8", "left"), right_topic=topic("png", "right"))
    plan = plan_bag_samples(bag, None, opt, tf="base_link:tool0")
    Q = np.array([smp.q for smp in read_session(d).samples])
    robot = ur5_table.robot
    P = STOP + MOVE
    assert plan.tf == ("base_link", "tool0") and plan.counts["joints"] == 0
    assert plan.counts["tf"] == int((T0 + len(Q) * P - MOVE - T0) * 40) + 1  # the flange's 40 Hz stamps
    for p in plan.pairs:
        i = int((p.t - T0) // P)
        assert p.t - T0 - i * P <= STOP + 0.05 and p.q.shape == (0,)
        np.testing.assert_allclose(p.T_base_tool, robot.fk_tool(Q[i]), atol=1e-6)
    assert {int((p.t - T0) // P) for p in plan.pairs} == set(range(8))
    assert len(plan.refused) >= 7 and all("tool moving: tf base_link -> tool0" in r for _, r in plan.refused)
    for t, _ in plan.refused:  # all in a move or within max_skew (+ a 40 Hz tf interval) of one
        assert not 0.075 < (t - T0) % P < STOP - 0.075
    # joints and poses together: the same pairs kept (the joint check is at least as strict here)
    both = plan_bag_samples(bag, robot.joint_names, opt, tf="base_link:tool0")
    assert [p.t for p in both.pairs] == [p.t for p in plan.pairs]
    for p in both.pairs:
        np.testing.assert_allclose(p.T_base_tool, robot.fk_tool(p.q), atol=1e-6)

    # tf that ends before the images do: the late pairs are refused, not extrapolated
    w = BagWriter(tmp_path / "late.mcap", "mcap")
    img = np.zeros((8, 10, 3), np.uint8)
    for k in range(6):
        t = T0 + k * 0.1
        w.add("/left/image_raw", "sensor_msgs/msg/Image", w.image(img, t, "bgr8"), t)
        w.add("/right/image_raw", "sensor_msgs/msg/Image", w.image(img, t, "bgr8"), t)
        if k < 3:
            w.add("/tf", "tf2_msgs/msg/TFMessage", w.tf(t, [("base_link", "tool0", np.eye(4))]), t)
    w.close()
    opt = BagOptions(left_topic="/left/image_raw", right_topic="/right/image_raw")
    late = plan_bag_samples(tmp_path / "late.mcap", None, opt, tf="base_link:tool0")
    assert [round(p.t, 3) for p in late.pairs] == [T0, T0 + 0.1, T0 + 0.2]
    assert [r for _, r in late.refused] == [
        f"t = {T0 + k * 0.1:.3f} s: tf base_link -> tool0: t = {T0 + k * 0.1:.3f} is after the last sample "
        f"({T0:.3f} .. {T0 + 0.2:.3f}) by more than `max_skew` 0.05 s (no extrapolation)"
        for k in (3, 4, 5)
    ]
