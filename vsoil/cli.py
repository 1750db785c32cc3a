"""The ``vsoil`` command line (also ``python -m vsoil``).

``vsoil --version`` prints the version.

``vsoil review RECORDING.rrd [--time T] [--screenshot out.png] [--timeout S]``
prints a table of what a Rerun recording holds (entities, components, time points,
time span, value ranges of the series) and, with ``--screenshot``, renders the
recording at time ``T`` with a headless Rerun viewer into a PNG.

Exit codes: 0 success; 1 the recording cannot be read; 2 usage error (argparse);
3 no screenshot: no renderer here (viewer missing or unable to open a graphics
adapter) or the timeout passed. The screenshot path never hangs: the viewer runs as a
subprocess under a hard timeout and is killed when it passes.
"""

from __future__ import annotations

import argparse
import json
import sys

EXIT_UNREADABLE = 1
EXIT_NO_RENDERER = 3


def _window_size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT, got {text!r}") from None
    if w < 64 or h < 64:
        raise argparse.ArgumentTypeError("window size must be at least 64x64")
    return w, h


def _positive(text):
    v = float(text)
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return v


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of the ``vsoil`` command (subcommand ``review``).

    Returns
    -------
    argparse.ArgumentParser
        The parser.
    """
    from vsoil import __version__

    p = argparse.ArgumentParser(prog="vsoil", description="vsoil command line tools")
    p.add_argument("--version", action="version", version=f"vsoil {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    r = sub.add_parser(
        "review",
        help="summarize a Rerun recording (.rrd) and optionally screenshot it headlessly",
        description="Print what a vsoil Rerun recording holds and, with --screenshot, render "
        "it at --time with a headless Rerun viewer (needs a Vulkan driver, e.g. Mesa "
        "lavapipe). Exit 3 when no renderer is available or the timeout passes.",
    )
    r.add_argument("recording", help="the .rrd file")
    r.add_argument("--time", type=float, default=None, metavar="T",
                   help="time cursor [s] on the 'time' timeline (default: end of recording)")
    r.add_argument("--screenshot", metavar="OUT.png", default=None,
                   help="write a screenshot of the viewer at --time to this PNG")
    r.add_argument("--timeout", type=_positive, default=60.0, metavar="S",
                   help="hard limit for the whole screenshot, seconds (default 60)")
    r.add_argument("--viewer", default=None, metavar="EXE",
                   help="rerun executable (default: $VSOIL_RERUN_VIEWER, else the binary "
                   "bundled with rerun-sdk, else 'rerun' on PATH)")
    r.add_argument("--window-size", type=_window_size, default=(1280, 800), metavar="WxH",
                   help="viewer size in logical points (default 1280x800)")
    r.add_argument("--settle", type=float, default=5.0, metavar="S",
                   help="seconds to let the viewer settle before the screenshot (default 5)")
    r.add_argument("--view", default=None, metavar="NAME",
                   help="capture only the view whose name starts with NAME (e.g. Passage)")
    r.add_argument("--json", action="store_true", help="print the summary as JSON")
    r.set_defaults(func=cmd_review)
    return p


def cmd_review(args) -> int:
    """Run ``vsoil review``: print a recording's summary and optionally render a screenshot.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments of the ``review`` subcommand.

    Returns
    -------
    int
        Exit code (0, 1 unreadable recording, 2 usage, 3 no renderer).
    """
    from vsoil.io import recording

    try:
        summary = recording.summarize(args.recording)
    except Exception as exc:  # noqa: BLE001 - any reader failure is a user-facing error
        print(f"vsoil review: cannot read {args.recording}: {exc}", file=sys.stderr)
        return EXIT_UNREADABLE
    if args.json:
        print(json.dumps(summary, indent=2, default=float))
    else:
        print(recording.format_summary(summary), end="")
    sys.stdout.flush()
    if not args.screenshot:
        return 0
    try:
        info = recording.render_screenshot(
            args.recording, args.screenshot, time=args.time, timeout=args.timeout,
            viewer=args.viewer, window_size=args.window_size, settle=args.settle,
            view=args.view,
        )
    except recording.RendererUnavailable as exc:
        print(f"vsoil review: no screenshot: {exc}", file=sys.stderr)
        return EXIT_NO_RENDERER
    except ValueError as exc:
        print(f"vsoil review: {exc}", file=sys.stderr)
        return 2
    print(f"\nscreenshot {info['path']} at time {info['time']:g} s "
          f"({info['bytes'] / 1e3:.0f} kB, {info['total_s']:.1f} s)")
    return 0


def main(argv=None) -> int:
    """Run the ``vsoil`` command line.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit code of the subcommand.
    """
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
