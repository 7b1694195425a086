"""Print what a PADlab session sends over OSC (see docs/streams.md).

    python examples/osc_receiver.py                  # listen on 127.0.0.1:9000
    python examples/osc_receiver.py --port 9001 --every 6
    padlab run PROTOCOL ... --osc 127.0.0.1:9000     # in another terminal

Only python-osc is needed, so this file can be copied next to a game engine
or any other program that wants the activations. Stop it with Ctrl-C, or give
``--count`` / ``--idle`` to stop by itself.
"""

from __future__ import annotations

import argparse
import sys

from pythonosc.dispatcher import Dispatcher
from pythonosc.osc_server import BlockingOSCUDPServer

#: Canonical emotion order of the N and C groups in /padlab/frame.
EMOTIONS = ("fear", "distress", "anger", "reproach", "joy", "relief", "satisfaction", "admiration")


def format_frame(args: tuple) -> str:
    """One line for a /padlab/frame message: trial, frame, time, PAD point and C."""
    trial, frame, time, p, a, d = args[:6]
    c = args[14:22]
    bars = " ".join(f"{e[:3]} {v:4.2f}" for e, v in zip(EMOTIONS, c, strict=True))
    return (
        f"trial {trial:3d} frame {frame:6d} t {time:9.3f}  "
        f"P {p:+.2f} A {a:+.2f} D {d:+.2f}  C {bars}"
    )


class Printer:
    """Dispatcher callbacks: print frames (every n-th) and every other message."""

    def __init__(self, every: int, out=sys.stdout):
        self.every = max(1, every)
        self.out = out
        self.received = 0
        self._frames = 0

    def on_frame(self, address: str, *args) -> None:
        self.received += 1
        if self._frames % self.every == 0:
            print(format_frame(args), file=self.out, flush=True)
        self._frames += 1

    def on_other(self, address: str, *args) -> None:
        self.received += 1
        print(address, *args, file=self.out, flush=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on")
    parser.add_argument("--port", type=int, default=9000)
    parser.add_argument("--every", type=int, default=1, help="print every N-th frame")
    parser.add_argument("--count", type=int, default=0, help="stop after N messages")
    parser.add_argument(
        "--idle", type=float, default=0.0, help="stop after this many seconds without a message"
    )
    args = parser.parse_args(argv)

    printer = Printer(args.every)
    dispatcher = Dispatcher()
    dispatcher.map("/padlab/frame", printer.on_frame)
    dispatcher.set_default_handler(printer.on_other)
    server = BlockingOSCUDPServer((args.host, args.port), dispatcher)
    server.timeout = args.idle or None
    timed_out = []
    server.handle_timeout = lambda: timed_out.append(True)
    print(f"listening on {args.host}:{args.port}", file=sys.stderr, flush=True)
    try:
        while not timed_out and (not args.count or printer.received < args.count):
            server.handle_request()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    print(f"{printer.received} messages received", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
