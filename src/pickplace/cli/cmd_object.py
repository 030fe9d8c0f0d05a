"""``pickplace object add-template``: make an object's texture template from a photo."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, group

ORDER = 51


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "object", "object definitions: texture templates")
    p = g.add_parser(
        "add-template",
        help="crop and rectify a texture template from a photo of the face",
        description="Rectify an object's top face from a photo given its four corners "
        "(order: the template's top-left, top-right, bottom-right, bottom-left = the object's "
        "(-x,+y), (+x,+y), (+x,-y), (-x,-y) top corners) and print the workcell YAML that "
        "attaches it.",
    )
    add_workcell_arg(p)
    p.add_argument("--object", required=True, help="object name in the workcell")
    p.add_argument("--image", required=True, help="photo showing the face")
    p.add_argument("--corners", required=True, help="'x1,y1 x2,y2 x3,y3 x4,y4' pixels, TL TR BR BL")
    p.add_argument(
        "--size-mm",
        nargs=2,
        type=float,
        metavar=("W", "H"),
        help="physical width (object x) and height (object y) of the face, mm "
        "(default: the object's box size)",
    )
    p.add_argument("--px-per-mm", type=float, help="template resolution (default: the photo's)")
    p.add_argument("--out", required=True, help="template PNG to write")
    p.set_defaults(func=run_add_template)


def run_add_template(args: argparse.Namespace) -> int:
    from pathlib import Path

    import cv2

    from pickplace.errors import InputError
    from pickplace.io import atomic_write_bytes
    from pickplace.vision.template import parse_corners, rectify_template, template_yaml_snippet
    from pickplace.workcell import load_workcell

    wc = load_workcell(args.workcell, check_home=False)
    spec = wc.object(args.object)
    if args.size_mm is not None:
        size_m = (args.size_mm[0] / 1000.0, args.size_mm[1] / 1000.0)
    elif spec.shape == "box":
        size_m = (spec.size[0], spec.size[1])
    else:
        raise InputError(
            f"--size-mm: object '{spec.name}' is a {spec.shape}; give the template's physical size"
        )
    if min(size_m) <= 0:
        raise InputError(f"--size-mm: the template needs a positive physical size, got {args.size_mm}")
    photo = cv2.imread(str(args.image), cv2.IMREAD_COLOR)
    if photo is None:
        raise InputError(f"--image {args.image}: cannot read as an image")
    res = rectify_template(
        photo,
        parse_corners(args.corners),
        size_m,
        None if args.px_per_mm is None else args.px_per_mm * 1000.0,
    )
    if res.n_features < 30:
        print(
            f"warning: only {res.n_features} ORB features in the template; matching needs texture "
            "(>= ~100 features is comfortable)"
        )
    ok, buf = cv2.imencode(".png", res.image)
    if not ok:
        raise InputError(f"--out {args.out}: cannot encode a PNG")
    atomic_write_bytes(args.out, buf.tobytes())
    h, w = res.image.shape[:2]
    print(f"template {w}x{h} px, {res.n_features} ORB features -> {args.out}")
    rel = Path(args.out)
    if wc.path is not None:
        try:
            rel = Path(args.out).resolve().relative_to(Path(wc.path).resolve().parent)
        except ValueError:
            rel = Path(args.out).resolve()
    print(template_yaml_snippet(spec.name, rel, size_m), end="")
    return 0
