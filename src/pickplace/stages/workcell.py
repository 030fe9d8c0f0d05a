"""The ``workcell`` stages: check a workcell (or a MoveIt scene and request), copy a shipped one."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.stages._common import PathLike, WorkcellArg, load
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    import numpy as np

    from pickplace.robot import Robot
    from pickplace.workcell import Workcell

__all__ = ["check_configuration", "describe_workcell", "workcell_check_stage", "workcell_copy_stage"]


def check_configuration(robot: Robot, label: str, q: np.ndarray) -> tuple[bool, list[str]]:
    """Whether ``q`` is within the joint limits and collision-free, with the report lines saying so.

    Parameters
    ----------
    robot : Robot
    label : str
        What ``q`` is (``home``, ``request start`` ...), for the lines.
    q : ndarray, shape (nq,)
        Joint configuration, radians.

    Returns
    -------
    ok : bool
    lines : list of str
        ``  ok   LABEL: ...`` or one ``  FAIL LABEL: ...`` line per problem.
    """
    bad = robot.limit_violations(q)
    pairs = robot.colliding_pairs(q)
    lines = []
    if bad:
        lines.append(f"  FAIL {label}: outside limits: {'; '.join(bad)}")
    if pairs:
        lines.append(f"  FAIL {label}: in collision: " + ", ".join(f"{a}-{b}" for a, b in pairs[:6]))
    if not bad and not pairs:
        lines.append(f"  ok   {label}: within limits and collision-free")
    return not bad and not pairs, lines


def describe_workcell(wc: Workcell, scene: PathLike | None = None) -> list[str]:
    """The lines ``workcell check`` prints about a workcell: robot, limits, obstacles, objects, rig.

    Parameters
    ----------
    wc : Workcell
    scene : path, optional
        The MoveIt scene whose objects replaced the obstacles (named in a line).

    Returns
    -------
    list of str
    """
    import numpy as np

    r = wc.robot
    lines = [
        f"workcell {wc.name} ({wc.path})",
        f"  robot   {r.describe()}",
        "  limits  "
        + ", ".join(
            f"{n} [{lo:.3f}, {hi:.3f}]" for n, lo, hi in zip(r.joint_names, r.lower, r.upper, strict=True)
        ),
    ]
    if scene is not None:
        lines.append(f"  scene   {scene}: {len(wc.obstacles)} obstacles replace the workcell's own")
    lines += [
        f"  obstacles ({len(wc.obstacles)}): " + ", ".join(f"{o.name}:{o.type}" for o in wc.obstacles),
        f"  objects ({len(wc.objects)}): "
        + ", ".join(f"{o.name}:{o.shape}{'+texture' if o.texture else ''}" for o in wc.objects),
        f"  places ({len(wc.places)}): " + ", ".join(p.name for p in wc.places),
    ]
    if wc.stereo is not None:
        w, h = wc.stereo.image_size
        lines.append(
            f"  stereo  {w}x{h}, baseline {wc.stereo.baseline * 1000:.1f} mm, left camera at "
            f"{np.round(wc.T_base_cam[:3, 3], 3).tolist()} m"
        )
    if wc.marker is not None:
        m = wc.marker
        kind = f"ChArUco {m.spec.text()}, " if m.is_charuco else "chessboard "
        lines.append(f"  marker  {kind}{m.cols}x{m.rows} inner corners, {m.square_m * 1000:.1f} mm squares")
    return lines


def workcell_check_stage(
    workcell: WorkcellArg = None,
    *,
    scene: PathLike | None = None,
    request: PathLike | None = None,
    robot: str | None = None,
) -> StageResult:
    """``workcell check``: load a workcell, describe it and check home (or a MoveIt request).

    Parameters
    ----------
    workcell : str or path, optional
        Workcell YAML or shipped name.
    scene : path, optional
        MoveIt planning-scene YAML: its objects replace the workcell's obstacles.
    request : path, optional
        MoveIt motion-plan request YAML: its start and goal are checked instead of home.
    robot : str, optional
        Robot name or URDF replacing the workcell's.

    Returns
    -------
    StageResult
        No outputs; ``lines`` is the report, ``ok`` False when a configuration is outside the limits or
        in collision; ``result`` the loaded :class:`~pickplace.workcell.Workcell`.
    """
    import numpy as np

    from pickplace.workcell import load_moveit_request, load_moveit_scene

    wc = load(workcell, check_home=False, robot_override=robot)
    if scene is not None:
        wc.replace_obstacles(load_moveit_scene(scene, np.linalg.inv(wc.T_world_base)))
    lines = describe_workcell(wc, scene)
    if request is not None:
        start, goal = load_moveit_request(request, wc.robot.joint_names)
        checks = [("request start", start), ("request goal", goal)]
    else:
        checks = [("home", wc.home)]
    ok = True
    for label, q in checks:
        good, more = check_configuration(wc.robot, label, q)
        ok &= good
        lines += more
    lines.append(f"  hash    {wc.hash()}")
    return StageResult({}, tuple(lines), (), wc, ok=ok)


def workcell_copy_stage(name: str | PathLike, dest: PathLike, *, force: bool = False) -> StageResult:
    """``workcell copy``: copy a shipped workcell (and its textures) to edit it as one's own.

    Parameters
    ----------
    name : str or path
        Shipped name or a workcell YAML.
    dest : path
        Destination folder, or a ``.yaml`` path.
    force : bool
        Replace files that exist at the destination.

    Returns
    -------
    StageResult
        ``outputs["workcell"]``: the copied YAML.
    """
    from pickplace.workcell import copy_workcell

    out = copy_workcell(name, dest, overwrite=force)
    return StageResult(
        {"workcell": Path(out)}, (f"wrote {out} (check it with: pickplace workcell check {out})",), (), None
    )
