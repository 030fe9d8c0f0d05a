"""``pickplace workcell check|copy``: check a workcell (or a MoveIt scene); copy a shipped one to edit."""

from __future__ import annotations

import argparse

from pickplace.cli._common import group, shipped_workcell_names

ORDER = 10


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "workcell", "inspect and check workcell files")
    p = g.add_parser("check", help="load a workcell, print it and check home (limits, collisions)")
    p.add_argument("workcell", nargs="?", default=None, help="workcell YAML or shipped name")
    p.add_argument("--scene", help="MoveIt planning-scene YAML: its objects replace the obstacles")
    p.add_argument("--request", help="MoveIt motion-plan request YAML: check its start and goal")
    p.add_argument(
        "--robot",
        help="robot name or URDF path replacing the workcell's robot (an SRDF beside the URDF is used)",
    )
    p.set_defaults(func=run_check)
    p = g.add_parser("copy", help="copy a shipped workcell (and its textures) to edit it as your own")
    p.add_argument("name", help=f"shipped name ({', '.join(shipped_workcell_names())}) or a workcell YAML")
    p.add_argument("dest", help="destination folder, or a .yaml path")
    p.add_argument("--force", action="store_true", help="replace files that exist at the destination")
    p.set_defaults(func=run_copy)


def run_copy(args: argparse.Namespace) -> int:
    from pickplace.workcell import copy_workcell

    out = copy_workcell(args.name, args.dest, overwrite=args.force)
    print(f"wrote {out} (check it with: pickplace workcell check {out})")
    return 0


def run_check(args: argparse.Namespace) -> int:
    import numpy as np

    from pickplace.workcell import load_moveit_request, load_moveit_scene, load_workcell

    wc = load_workcell(args.workcell, check_home=False, robot_override=args.robot)
    r = wc.robot
    print(f"workcell {wc.name} ({wc.path})")
    print(f"  robot   {r.describe()}")
    print(
        "  limits  "
        + ", ".join(
            f"{n} [{lo:.3f}, {hi:.3f}]" for n, lo, hi in zip(r.joint_names, r.lower, r.upper, strict=True)
        )
    )
    if args.scene:
        wc.replace_obstacles(load_moveit_scene(args.scene, np.linalg.inv(wc.T_world_base)))
        print(f"  scene   {args.scene}: {len(wc.obstacles)} obstacles replace the workcell's own")
    print(f"  obstacles ({len(wc.obstacles)}): " + ", ".join(f"{o.name}:{o.type}" for o in wc.obstacles))
    print(
        f"  objects ({len(wc.objects)}): "
        + ", ".join(f"{o.name}:{o.shape}{'+texture' if o.texture else ''}" for o in wc.objects)
    )
    print(f"  places ({len(wc.places)}): " + ", ".join(p.name for p in wc.places))
    if wc.stereo is not None:
        w, h = wc.stereo.image_size
        print(
            f"  stereo  {w}x{h}, baseline {wc.stereo.baseline * 1000:.1f} mm, left camera at "
            f"{np.round(wc.T_base_cam[:3, 3], 3).tolist()} m"
        )
    if wc.marker is not None:
        m = wc.marker
        print(f"  marker  chessboard {m.cols}x{m.rows} inner corners, {m.square_m * 1000:.1f} mm squares")
    ok = True

    def check(label: str, q: np.ndarray) -> None:
        nonlocal ok
        bad = r.limit_violations(q)
        pairs = r.colliding_pairs(q)
        if bad:
            ok = False
            print(f"  FAIL {label}: outside limits: {'; '.join(bad)}")
        if pairs:
            ok = False
            print(f"  FAIL {label}: in collision: " + ", ".join(f"{a}-{b}" for a, b in pairs[:6]))
        if not bad and not pairs:
            print(f"  ok   {label}: within limits and collision-free")

    if args.request:
        start, goal = load_moveit_request(args.request, r.joint_names)
        check("request start", start)
        check("request goal", goal)
    else:
        check("home", wc.home)
    print(f"  hash    {wc.hash()}")
    return 0 if ok else 1
