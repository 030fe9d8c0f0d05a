"""``pickplace view``: the workcell and its results as a 3D page in the browser."""

from __future__ import annotations

import argparse
import sys

from pickplace.cli._common import add_workcell_arg, emit

ORDER = 80


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "view",
        help="serve a 3D page of the cell: robot, obstacles, cameras, detections, boards, the plan animated",
    )
    add_workcell_arg(p)
    p.add_argument("--plan", help="plan.json (from 'pickplace plan'): animated, with the tool path")
    p.add_argument("--detections", help="detections.json (from 'pickplace detect')")
    p.add_argument("--handeye", help="handeye.yaml: the calibrated camera pose (and the board mount)")
    p.add_argument("--session", help="capture session folder: the board pose of every sample")
    p.add_argument(
        "--port", type=int, default=8080, help="port to listen on (default 8080; 0: any free port)"
    )
    p.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default 127.0.0.1: this machine only; 0.0.0.0: the whole network)",
    )
    p.set_defaults(func=run_view)


def _interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt  # SIGTERM stops the viewer as Ctrl-C does


def run_view(args: argparse.Namespace) -> int:
    import signal
    import time

    from pickplace.view.serve import is_loopback, start_view_server, viser_available

    if not viser_available():
        print("pickplace: error: the viewer needs viser: pip install 'pickplace[view]'", file=sys.stderr)
        return 2
    from pickplace.stages import view_stage

    res = view_stage(args.workcell, args.plan, args.detections, args.handeye, args.session)
    emit(res)
    view = start_view_server(res.result, args.host, args.port)
    if not is_loopback(args.host):
        print(
            f"  warning: listening on {args.host}: anyone on that network can see the cell", file=sys.stderr
        )
    # the handlers and the loop before the address is out: a Ctrl-C or SIGTERM sent as soon as the
    # address is read must land inside the loop, which stops the server. SIGINT's own handler too: a
    # process started in the background by a shell without job control inherits SIGINT ignored, and
    # Python then leaves it ignored (the viewer could not be stopped by Ctrl-C or kill -INT)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, _interrupt)
    try:
        print(f"open {view.url} in a browser (Ctrl-C stops)", flush=True)
        while True:
            time.sleep(0.5)
    except KeyboardInterrupt:
        pass
    finally:
        view.stop()
    print("stopped", flush=True)
    return 0
