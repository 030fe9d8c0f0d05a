"""``pickplace object add-template``: make an object's texture template from a photo."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit, group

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
    from pickplace.stages import object_template_stage

    res = object_template_stage(
        args.image,
        args.object,
        args.corners,
        args.out,
        args.workcell,
        size_mm=None if args.size_mm is None else tuple(args.size_mm),
        px_per_mm=args.px_per_mm,
    )
    return emit(res)
