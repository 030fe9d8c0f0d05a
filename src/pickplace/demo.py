"""``pickplace demo``: the whole pipeline on a simulated workcell, with a report.

The demo calls the stage functions of the ``pickplace`` verbs (:mod:`pickplace.stages`, the same
functions the CLI calls), in order, inside the output folder, so that every arrow of the pipeline is a
file on disk and each stage can be re-run alone with the command the report prints (and that its files
record as their command):

simulate stereo-calibration -> calibrate stereo -> calibrate plan-poses -> simulate calibration ->
calibrate handeye -> simulate scene -> detect -> roadmap build -> plan -> report.

Only the last step is the demo's own: it compares the files the stages wrote with the simulator's
ground truth and writes ``report.md`` with its figures. The output folder is built in a temporary
sibling and moved into place only when every stage succeeded, so a failed demo never destroys an
earlier one.
"""

from __future__ import annotations

import contextlib
import json
import os
import shlex
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from pickplace.errors import CheckFailed, InputError, PickplaceError
from pickplace.geometry import rotation_error_deg, translation_error
from pickplace.io import atomic_output_dir, atomic_write_json, atomic_write_text, read_yaml, recording_command

if TYPE_CHECKING:
    from pickplace.stages import StageResult
    from pickplace.workcell import ObjectSpec, Workcell

__all__ = [
    "DemoOptions",
    "DemoStage",
    "DemoResult",
    "demo_stages",
    "run_demo",
    "evaluate_demo",
    "summary_lines",
]


@dataclass(frozen=True)
class DemoOptions:
    """Sizes of the demo. The defaults are the full demo; tests use smaller ones."""

    workcell: str | None = None
    seed: int = 0
    stereo_views: int = 20
    handeye_poses: int = 20
    image_scale: float = 1.0
    roadmap_milestones: int = 300
    object: str | None = None
    place: str | None = None
    planner: str = "prm"
    setup: str = "eye-to-hand"


@dataclass(frozen=True)
class DemoStage:
    """One stage: a title, the ``pickplace`` arguments that run it alone (paths relative to the output),
    the files it writes, and the stage function call (:mod:`pickplace.stages`) the demo makes.
    """

    title: str
    argv: tuple[str, ...]
    outputs: tuple[str, ...]
    call: Callable[[], StageResult] | None = field(default=None, compare=False, repr=False)

    @property
    def command(self) -> str:
        """The stage as the shell command that runs it (``pickplace ...``, arguments quoted)."""
        return "pickplace " + " ".join(shlex.quote(a) for a in self.argv)


@dataclass(frozen=True)
class DemoResult:
    """What the demo measured: stage timings and errors against the simulator's ground truth."""

    out_dir: Path
    stage_s: dict[str, float]
    summary: dict[str, Any]
    report: Path
    total_s: float = 0.0
    warnings: tuple[str, ...] = field(default=())


def _workcell_arg(workcell: str | None) -> str:
    from pickplace.workcell import DEFAULT_WORKCELL, shipped_workcells

    if workcell is None:
        return DEFAULT_WORKCELL
    if workcell in shipped_workcells():
        return workcell
    return str(Path(workcell).resolve())


def demo_stages(
    opts: DemoOptions,
    object_name: str,
    place_name: str,
    board: str,
    square_m: float,
    look_joints: Sequence[float] | None = None,
) -> list[DemoStage]:
    """The stages of the demo: each its ``pickplace`` command line and the stage function call that
    does the same (paths relative to the output folder).

    ``opts.setup`` eye-in-hand: the stereo head rides on the tool; its calibration poses come from
    ``calibrate plan-poses --setup eye-in-hand`` (around the simulator's nominal wrist mount and board
    pose, written to ``nominal.yaml``), the session is simulated eye-in-hand at them, the scene is seen
    from the wrist at ``look_joints`` and detected there.
    """
    from pickplace import stages as S

    if opts.setup == "eye-in-hand":
        return _eye_in_hand_stages(opts, object_name, place_name, board, square_m, look_joints)

    w = _workcell_arg(opts.workcell)
    s = str(opts.seed)
    scale = ["--image-scale", f"{opts.image_scale:g}"] if opts.image_scale != 1.0 else []
    look = {"image_scale": opts.image_scale}
    # a chessboard "COLSxROWS" (inner corners) or a ChArUco spec (the workcell's marker.board)
    stereo_board = board if board.startswith("charuco") else tuple(int(v) for v in board.split("x"))
    return [
        DemoStage(
            "simulate stereo-calibration images",
            ("simulate", "stereo-calibration", "--workcell", w, "--views", str(opts.stereo_views))
            + ("--seed", s, "--out", "stereo_images", *scale),
            ("stereo_images",),
            lambda: S.simulate_stereo_stage("stereo_images", w, opts.stereo_views, opts.seed, **look),
        ),
        DemoStage(
            "calibrate stereo",
            ("calibrate", "stereo", "--images", "stereo_images", "--board", board)
            + ("--square", f"{square_m:g}", "--out", "stereo.yaml", "--report", "stereo_report.md"),
            ("stereo.yaml", "stereo_report.md"),
            lambda: S.calibrate_stereo_stage(
                "stereo_images",
                float(f"{square_m:g}"),
                "stereo.yaml",
                stereo_board,
                report="stereo_report.md",
            ),
        ),
        DemoStage(
            "plan calibration poses",
            ("calibrate", "plan-poses", "--workcell", w, "--n", str(opts.handeye_poses))
            + ("--seed", s, "--out", "poses.csv"),
            ("poses.csv",),
            lambda: S.plan_poses_stage("poses.csv", w, opts.handeye_poses, opts.seed),
        ),
        DemoStage(
            "simulate the capture session",
            ("simulate", "calibration", "--workcell", w, "--poses", str(opts.handeye_poses))
            + ("--joints-from", "poses.csv", "--seed", s, "--out", "session", *scale),
            ("session",),
            lambda: S.simulate_session_stage(
                "session", w, opts.handeye_poses, opts.seed, joints_from="poses.csv", **look
            ),
        ),
        DemoStage(
            "calibrate hand-eye",
            ("calibrate", "handeye", "--session", "session", "--stereo", "stereo.yaml", "--workcell", w)
            + ("--out", "handeye.yaml", "--report", "handeye_report.md"),
            ("handeye.yaml", "handeye_report.md"),
            lambda: S.calibrate_handeye_stage(
                "handeye.yaml", "session", "stereo.yaml", w, report="handeye_report.md"
            ),
        ),
        DemoStage(
            "simulate a scene",
            ("simulate", "scene", "--workcell", w, "--seed", s, "--out", "scene", *scale),
            ("scene",),
            lambda: S.simulate_scene_stage("scene", w, opts.seed, **look),
        ),
        DemoStage(
            "detect the objects",
            ("detect", "--left", "scene/left.png", "--right", "scene/right.png", "--stereo", "stereo.yaml")
            + ("--handeye", "handeye.yaml", "--workcell", w, "--out", "detections.json")
            + ("--overlay", "overlay.png"),
            ("detections.json", "overlay.png"),
            lambda: S.detect_stage(
                "scene/left.png",
                "scene/right.png",
                "detections.json",
                w,
                "stereo.yaml",
                "handeye.yaml",
                overlay="overlay.png",
            ),
        ),
        DemoStage(
            "build the PRM roadmap",
            ("roadmap", "build", "--workcell", w, "--milestones", str(opts.roadmap_milestones))
            + ("--seed", s, "--out", "roadmap.npz"),
            ("roadmap.npz",),
            lambda: S.roadmap_build_stage("roadmap.npz", w, None, opts.roadmap_milestones, seed=opts.seed),
        ),
        DemoStage(
            f"plan pick-and-place of {object_name} to {place_name}",
            ("plan", "--workcell", w, "--detections", "detections.json", "--object", object_name)
            + ("--place", place_name, "--planner", opts.planner, "--roadmap", "roadmap.npz")
            + ("--out", "plan.json", "--csv", "plan.csv"),
            ("plan.json", "plan.csv"),
            lambda: S.plan_stage(
                "detections.json",
                object_name,
                place_name,
                "plan.json",
                w,
                planner=opts.planner,
                roadmap="roadmap.npz",
                csv="plan.csv",
            ),
        ),
    ]


def _eye_in_hand_stages(
    opts: DemoOptions,
    object_name: str,
    place_name: str,
    board: str,
    square_m: float,
    look_joints: Sequence[float] | None,
) -> list[DemoStage]:
    """The demo with the stereo head on the tool: calibrate it, look at the table from the wrist."""
    from pickplace import stages as S

    if look_joints is None:
        raise ValueError("eye-in-hand demo stages need look_joints")
    base = demo_stages(replace(opts, setup="eye-to-hand"), object_name, place_name, board, square_m)
    w = _workcell_arg(opts.workcell)
    s = str(opts.seed)
    scale = ["--image-scale", f"{opts.image_scale:g}"] if opts.image_scale != 1.0 else []
    look = {"image_scale": opts.image_scale}
    q = [float(v) for v in look_joints]
    qtxt = ",".join(f"{v:.6f}" for v in q)
    by = {st.title: st for st in base}
    return [
        by["simulate stereo-calibration images"],
        by["calibrate stereo"],
        DemoStage(
            "plan eye-in-hand calibration poses",
            ("calibrate", "plan-poses", "--setup", "eye-in-hand", "--nominal", "nominal.yaml")
            + ("--workcell", w, "--n", str(opts.handeye_poses), "--seed", s, "--out", "poses.csv"),
            ("nominal.yaml", "poses.csv"),
            lambda: _plan_eye_in_hand_poses(w, opts),
        ),
        DemoStage(
            "simulate the eye-in-hand capture session",
            ("simulate", "calibration", "--setup", "eye-in-hand", "--workcell", w, "--joints-from")
            + ("poses.csv", "--seed", s, "--out", "session", *scale),
            ("session",),
            lambda: S.simulate_session_stage(
                "session",
                w,
                opts.handeye_poses,
                opts.seed,
                setup="eye-in-hand",
                joints_from="poses.csv",
                **look,
            ),
        ),
        by["calibrate hand-eye"],
        DemoStage(
            "simulate a scene seen from the wrist",
            ("simulate", "scene", "--workcell", w, "--seed", s, f"--joints={qtxt}", "--out", "scene", *scale),
            ("scene",),
            lambda: S.simulate_scene_stage("scene", w, opts.seed, joints=q, **look),
        ),
        DemoStage(
            "detect the objects",
            ("detect", "--left", "scene/left.png", "--right", "scene/right.png", "--stereo", "stereo.yaml")
            + ("--handeye", "handeye.yaml", f"--joints={qtxt}", "--workcell", w, "--out", "detections.json")
            + ("--overlay", "overlay.png"),
            ("detections.json", "overlay.png"),
            lambda: S.detect_stage(
                "scene/left.png",
                "scene/right.png",
                "detections.json",
                w,
                "stereo.yaml",
                "handeye.yaml",
                overlay="overlay.png",
                joints=q,
            ),
        ),
        by["build the PRM roadmap"],
        base[-1],
    ]


def _plan_eye_in_hand_poses(w: str, opts: DemoOptions) -> Any:
    """``nominal.yaml`` (the simulator's wrist mount and board pose: what a user knows roughly from the
    CAD) and the eye-in-hand calibration poses planned around it.
    """
    from pickplace import stages as S
    from pickplace.io import atomic_write_yaml
    from pickplace.sim.eye_in_hand import DEFAULT_T_TOOL_CAM, default_board_pose
    from pickplace.workcell import load_workcell

    T_board = default_board_pose(load_workcell(w))
    atomic_write_yaml(
        "nominal.yaml", {"T_tool_cam": DEFAULT_T_TOOL_CAM.tolist(), "T_base_board": T_board.tolist()}
    )
    return S.plan_poses_stage(
        "poses.csv", w, opts.handeye_poses, opts.seed, setup="eye-in-hand", nominal="nominal.yaml"
    )


@contextlib.contextmanager
def _cwd(path: Path):
    old = Path.cwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(old)


@contextlib.contextmanager
def _kernel_warm_up():
    """Compile the detection kernels, then the collision kernel (once per machine: numba's on-disk
    cache) in a second process while the first stages run, so that a fresh machine does not wait for
    them when the demo detects and plans.
    """
    import subprocess
    import sys

    code = (  # a failed detection warm-up (its kernels then compile when used) must not stop the other
        "import contextlib\n"
        "from pickplace.planning.collision_kernel import warm_up as collision\n"
        "with contextlib.suppress(Exception):\n"
        "    from pickplace.vision._kernels import warm_up as detection\n"
        "    detection()\n"
        "collision()\n"
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", code],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        yield proc
    finally:
        try:
            proc.wait(timeout=120)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _await_warm_up(proc, timeout_s: float = 120.0) -> None:
    """Let the warm-up process finish before a stage that needs its kernels: a kernel not yet in
    numba's cache would be compiled a second time here, beside the warm-up on the other core.
    """
    import subprocess

    with contextlib.suppress(subprocess.TimeoutExpired):
        proc.wait(timeout=timeout_s)


def _run_stage(stage: DemoStage) -> str:
    """Run one stage's function, recording the stage's own command; the last line it has to say."""
    if stage.call is None:
        raise InputError(f"demo stage '{stage.title}' has no stage function to call")
    rerun = f"rerun it alone: {stage.command}"
    with recording_command(stage.command):
        try:
            res = stage.call()
        except PickplaceError as e:
            kind = CheckFailed if isinstance(e, CheckFailed) else InputError
            raise kind(f"demo stage '{stage.title}' failed: {e} — {rerun}") from e
    said = [*res.lines, *(f"  warning: {w}" for w in res.warnings)]
    if not res.ok:
        raise CheckFailed(f"demo stage '{stage.title}' failed: {said[-1] if said else '?'} — {rerun}")
    return said[-1] if said else ""


def run_demo(
    out_dir: str | Path, options: DemoOptions | None = None, log: Callable[[str], None] = print
) -> DemoResult:
    """Run the whole pipeline into ``out_dir`` (replaced only on success) and write the report."""
    from pickplace.workcell import load_workcell

    opts = options or DemoOptions()
    out_dir = Path(out_dir).resolve()
    wc = load_workcell(opts.workcell)
    if wc.stereo is None or wc.marker is None or not wc.objects or not wc.places or wc.table is None:
        raise InputError(
            f"{wc.path}: the demo needs a workcell with stereo, marker, table, objects and places"
        )
    obj = (
        wc.object(opts.object).name
        if opts.object
        else next((o.name for o in wc.objects if o.texture is not None), wc.objects[0].name)
    )
    place = wc.place(opts.place).name if opts.place else wc.places[0].name
    m = wc.marker
    look_q = None
    if opts.setup == "eye-in-hand":
        from pickplace.sim.eye_in_hand import DEFAULT_T_TOOL_CAM, look_configuration

        look_q = look_configuration(wc, DEFAULT_T_TOOL_CAM)[0]
    elif opts.setup != "eye-to-hand":
        raise InputError(f"`setup` {opts.setup}: use eye-to-hand or eye-in-hand")
    board = m.board.text() if m.is_charuco else f"{m.cols}x{m.rows}"
    stages = demo_stages(opts, obj, place, board, m.square_m, look_q)
    t_all = time.perf_counter()
    stage_s: dict[str, float] = {}
    outputs: dict[str, str] = {}
    with _kernel_warm_up() as warm, atomic_output_dir(out_dir, [wc.path], kind="demo") as tmp, _cwd(tmp):
        for k, st in enumerate(stages, start=1):
            log(f"[{k}/{len(stages) + 1}] {st.title} ...")
            t0 = time.perf_counter()
            if st.argv[:1] in (("detect",), ("roadmap",), ("plan",)):
                _await_warm_up(warm)
            outputs[st.title] = _run_stage(st)
            stage_s[st.title] = time.perf_counter() - t0
            log(f"      {stage_s[st.title]:.1f} s  {outputs[st.title][:150]}")
        log(f"[{len(stages) + 1}/{len(stages) + 1}] evaluate against ground truth and write the report ...")
        t0 = time.perf_counter()
        summary = evaluate_demo(Path("."), wc, obj)
        stage_s["report"] = time.perf_counter() - t0
        total = time.perf_counter() - t_all
        summary["stage_s"] = stage_s
        summary["total_s"] = total
        summary["object"], summary["place"] = obj, place
        atomic_write_json("summary.json", summary)
        _write_report(Path("."), wc, stages, summary, outputs, opts, out_dir)
    result = DemoResult(out_dir, stage_s, summary, out_dir / "report.md", total)
    for line in summary_lines(summary):
        log(line)
    log(f"report: {result.report}")
    return result


# ------------------------------------------------------------------------------------------ evaluation
def _gt(path: Path) -> dict[str, Any]:
    return read_yaml(path)


def _stereo_errors(stereo_path: Path, gt: dict[str, Any]) -> dict[str, Any]:
    from pickplace.camera import read_stereo_yaml

    rig = read_stereo_yaml(stereo_path)
    out: dict[str, Any] = {}
    for side, cam in (("left", rig.left), ("right", rig.right)):
        K = np.asarray(gt[side]["K"], float)
        out[f"{side}_focal_pct"] = float(
            100 * max(abs(cam.K[0, 0] / K[0, 0] - 1), abs(cam.K[1, 1] / K[1, 1] - 1))
        )
        out[f"{side}_principal_px"] = float(np.hypot(cam.K[0, 2] - K[0, 2], cam.K[1, 2] - K[1, 2]))
    T_gt = np.asarray(gt["T"], float).reshape(3)
    out["baseline_pct"] = float(100 * abs(np.linalg.norm(rig.T) / np.linalg.norm(T_gt) - 1))
    out["rotation_deg"] = rotation_error_deg(rig.R, np.asarray(gt["R"], float))
    for k in ("rms_left", "rms_right", "rms_stereo", "epipolar_px"):
        v = rig.extra.get(k)
        if isinstance(v, int | float):
            out[k] = float(v)
    return out


def _object_errors(det: dict[str, Any], T_gt: np.ndarray, spec: ObjectSpec | None) -> dict[str, float]:
    T = np.asarray(det["T_base_obj"], float)
    pos_mm = 1000 * translation_error(T, T_gt)
    if spec is not None and spec.shape == "cylinder":  # free yaw: only the axis direction counts
        c = float(np.clip(T[:3, 2] @ T_gt[:3, 2], -1, 1))
        rot = float(np.degrees(np.arccos(c)))
    else:  # a box is symmetric under a half turn about its z axis
        flip = np.diag([-1.0, -1.0, 1.0, 1.0])
        rot = min(rotation_error_deg(T, T_gt), rotation_error_deg(T, T_gt @ flip))
    return {"position_mm": float(pos_mm), "rotation_deg": rot}


def evaluate_demo(root: Path, wc: Workcell, object_name: str) -> dict[str, Any]:
    """Compare the stage outputs under ``root`` with the simulator's ground truth."""
    from pickplace.calibration.handeye import read_handeye

    s: dict[str, Any] = {}
    gt_st = _gt(root / "stereo_images" / "ground_truth.yaml")
    s["stereo"] = _stereo_errors(root / "stereo.yaml", gt_st)
    gt_he = _gt(root / "session" / "ground_truth.yaml")
    he = read_handeye(root / "handeye.yaml")
    name = "T_tool_cam" if he.setup == "eye-in-hand" else "T_base_cam"
    T_true = np.asarray(gt_he[name], float)
    T_est = he.T_tool_cam if he.setup == "eye-in-hand" else he.T_base_cam
    s["handeye"] = {
        "setup": he.setup,
        "transform": name,
        f"{name}_mm": 1000 * translation_error(T_est, T_true),
        f"{name}_deg": rotation_error_deg(T_est, T_true),
    }
    raw_he = read_yaml(root / "handeye.yaml")
    for k in ("samples_used", "samples_rejected"):
        if k in raw_he:
            v = raw_he[k]
            s["handeye"][k] = len(v) if isinstance(v, list) else v
    gt_sc = _gt(root / "scene" / "ground_truth.yaml")
    # per object its best-scored instance (the one plan picks by name)
    found = json.loads((root / "detections.json").read_text())
    dets = {d["name"]: d for d in sorted(found, key=lambda d: d.get("score", 0.0))}
    objs = {}
    for o in gt_sc.get("objects", []):
        name = o["name"]
        spec = next((x for x in wc.objects if x.name == name), None)
        if name in dets:
            T_gt = np.asarray(o["T_base_obj"], float)
            objs[name] = {"found": True, **_object_errors(dets[name], T_gt, spec)}
        else:
            objs[name] = {"found": False}
    present = {o["name"] for o in gt_sc.get("objects", [])}
    objs.update({n: {"found": True, "false_positive": True} for n in dets if n not in present})
    s["detection"] = objs
    plan = json.loads((root / "plan.json").read_text())
    s["plan"] = {
        "plan_s": plan["totals"]["plan_s"],
        "length_rad": plan["totals"]["length_rad"],
        "duration_s": plan["totals"]["duration_s"],
        "segments": [
            {
                "name": g["name"],
                "kind": g.get("kind"),
                "planner": g.get("planner"),
                "plan_s": g.get("plan_s"),
                "length_rad": g.get("length_rad"),
                "waypoints": len(g["waypoints"]),
            }
            for g in plan["segments"]
        ],
        "grasp": plan.get("grasp", {}).get("name"),
    }
    return s


def summary_lines(s: dict[str, Any]) -> list[str]:
    """The final summary the demo prints."""
    st, he = s["stereo"], s["handeye"]
    lines = [
        "",
        "summary (errors against the simulator's ground truth)",
        f"  stereo    focal {st['left_focal_pct']:.3f} % / {st['right_focal_pct']:.3f} %, principal point "
        f"{st['left_principal_px']:.2f} / {st['right_principal_px']:.2f} px, baseline "
        f"{st['baseline_pct']:.3f} %, R {st['rotation_deg']:.4f} deg",
        f"  hand-eye  {he['transform']} {he[he['transform'] + '_mm']:.3f} mm, "
        f"{he[he['transform'] + '_deg']:.4f} deg",
    ]
    for name, d in s["detection"].items():
        if d.get("false_positive"):
            lines.append(f"  detect    {name}: reported but not in the scene (false positive)")
        elif d["found"]:
            lines.append(f"  detect    {name}: {d['position_mm']:.2f} mm, {d['rotation_deg']:.2f} deg")
        else:
            lines.append(f"  detect    {name}: not found")
    p = s["plan"]
    lines.append(
        f"  plan      {s.get('object')} -> {s.get('place')}: {len(p['segments'])} segments, "
        f"{p['length_rad']:.2f} rad, planned in {p['plan_s']:.2f} s, trajectory {p['duration_s']:.1f} s"
    )
    lines.append(f"  total     {s.get('total_s', 0):.1f} s")
    return lines


# ---------------------------------------------------------------------------------------------- report
def _write_report(
    root: Path,
    wc: Workcell,
    stages: list[DemoStage],
    s: dict[str, Any],
    outputs: dict[str, str],
    opts: DemoOptions,
    final_dir: Path | str = ".",
) -> None:
    from pickplace.calibration.handeye import read_handeye
    from pickplace.report import markdown_table, plot_joint_paths, plot_workcell_3d

    plan = json.loads((root / "plan.json").read_text())
    traj = plan["trajectory"]
    t, q = np.asarray(traj["t"], float), np.asarray(traj["q"], float)
    # the trajectory stops at every waypoint: a segment starts where its first waypoint is reached
    bounds, k = [], 0
    for g in plan["segments"]:
        w0 = np.asarray(g["waypoints"][0], float)
        hit = np.flatnonzero(np.abs(q[k:] - w0).max(axis=1) < 2e-3)
        if hit.size:
            k += int(hit[0])
            bounds.append((float(t[k]), g["name"]))
    plot_joint_paths(root / "joint_paths.png", t, q, plan["joint_names"], bounds)
    robot = wc.robot
    tool = np.array([robot.fk_tool(qi)[:3, 3] for qi in q[:: max(1, len(q) // 400)]])
    dets = json.loads((root / "detections.json").read_text())
    objs = [
        (wc.object(d["name"]), np.asarray(d["T_base_obj"], float))
        for d in dets
        if any(o.name == d["name"] for o in wc.objects)
    ]
    he = read_handeye(root / "handeye.yaml")
    T_cam_plot = he.T_base_cam
    if he.T_base_cam is None:  # eye-in-hand: the camera where the scene was seen from
        T_cam_plot = np.asarray(read_yaml(root / "scene" / "ground_truth.yaml")["T_base_cam"], float)
    wps = np.vstack([np.asarray(g["waypoints"], float) for g in plan["segments"]])
    show = [wps[0], *[np.asarray(g["waypoints"], float)[-1] for g in plan["segments"][:3]]]
    plot_workcell_3d(
        root / "workcell_3d.png",
        wc,
        tool_path=tool,
        q_show=show,
        objects=objs,
        T_base_cam=T_cam_plot,
        title=f"{wc.name}: planned tool path",
    )
    st, hd = s["stereo"], s["handeye"]
    md = [
        f"# pickplace demo — {wc.name}",
        "",
        f"Seed {opts.seed}; the whole pipeline on the simulated workcell, each stage a `pickplace` verb "
        f"reading and writing the files below. Total {s['total_s']:.1f} s.",
        "",
        "## Results against the simulator's ground truth",
        "",
        markdown_table(
            ["stage", "figure", "value"],
            [
                [
                    "stereo",
                    "focal length error left / right",
                    f"{st['left_focal_pct']:.3f} % / {st['right_focal_pct']:.3f} %",
                ],
                [
                    "stereo",
                    "principal point error left / right",
                    f"{st['left_principal_px']:.2f} / {st['right_principal_px']:.2f} px",
                ],
                ["stereo", "baseline error", f"{st['baseline_pct']:.3f} %"],
                ["stereo", "rotation between the cameras", f"{st['rotation_deg']:.4f} deg"],
                [
                    "stereo",
                    "RMS left / right / stereo",
                    " / ".join(f"{st[k]:.3f}" for k in ("rms_left", "rms_right", "rms_stereo") if k in st)
                    + " px",
                ],
                [
                    "hand-eye",
                    f"{hd['transform']} error ({hd['setup']})",
                    f"{hd[hd['transform'] + '_mm']:.3f} mm, {hd[hd['transform'] + '_deg']:.4f} deg",
                ],
            ],
        ),
        "",
        "### Detection",
        "",
        markdown_table(
            ["object", "found", "position error (mm)", "rotation error (deg)"],
            [
                [
                    n,
                    "yes" if d["found"] else "no",
                    f"{d['position_mm']:.2f}" if "position_mm" in d else "–",
                    f"{d['rotation_deg']:.2f}" if "rotation_deg" in d else "–",
                ]
                for n, d in s["detection"].items()
            ],
        ),
        "",
        "Boxes are compared modulo their half-turn symmetry about z, cylinders by their axis only.",
        "",
        "![detection overlay](overlay.png)",
        "",
        "### Plan",
        "",
        f"{s['object']} → {s['place']}, grasp `{s['plan']['grasp']}`: planned in "
        f"{s['plan']['plan_s']:.2f} s, "
        f"{s['plan']['length_rad']:.2f} rad of joint motion, {s['plan']['duration_s']:.1f} s trajectory.",
        "",
        markdown_table(
            ["segment", "kind", "planner", "waypoints", "length (rad)", "plan (s)"],
            [
                [
                    g["name"],
                    g["kind"],
                    g["planner"],
                    g["waypoints"],
                    f"{g['length_rad']:.3f}",
                    f"{g['plan_s']:.3f}" if g["plan_s"] is not None else "–",
                ]
                for g in s["plan"]["segments"]
            ],
        ),
        "",
        "![joint paths](joint_paths.png)",
        "",
        "![workcell and tool path](workcell_3d.png)",
        "",
        "The same cell in 3D in the browser, the plan animated (`pip install 'pickplace[view]'`; from the "
        "output folder):",
        "",
        "```bash",
        f"pickplace view --workcell {shlex.quote(_workcell_arg(opts.workcell))} --plan plan.json "
        "--detections detections.json"
        + (" --handeye handeye.yaml --session session" if opts.setup == "eye-to-hand" else ""),
        "```",
        "",
        "## Calibration reports",
        "",
        "- [stereo calibration report](stereo_report.md) (per-view errors, coverage, rectification)",
        "- [hand-eye report](handeye_report.md) (per-sample residuals, OpenCV methods side by side)",
        "",
        "## Stages, their files and how to rerun each alone",
        "",
        f"Run these from the output folder (`cd {final_dir}`):",
        "",
    ]
    for k, stg in enumerate(stages, start=1):
        md += [
            f"{k}. **{stg.title}** ({s['stage_s'][stg.title]:.1f} s) → "
            + ", ".join(f"`{o}`" for o in stg.outputs),
            "",
            "   ```bash",
            f"   {stg.command}",
            "   ```",
            "",
        ]
    md += [
        f"Evaluation and this report: `summary.json`, `report.md`, `joint_paths.png`, `workcell_3d.png` "
        f"({s['stage_s']['report']:.1f} s)."
    ]
    atomic_write_text(root / "report.md", "\n".join(md) + "\n")
