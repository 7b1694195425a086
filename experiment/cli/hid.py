"""``padlab hid decode --descriptor HEX_OR_FILE [--report HEX]``: read a HID descriptor."""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path
from typing import Any

from experiment.files.errors import UsageError

_COMMENTS = re.compile(r"/\*.*?\*/|(//|#)[^\n]*", re.DOTALL)


def _as_text(data: bytes) -> str | None:
    """The file as text (comments removed) if it is printable ASCII, else None (binary)."""
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError:
        return None
    if not all(c.isprintable() or c in "\r\n\t" for c in text):
        return None
    return _COMMENTS.sub(" ", text)


def parse_hex(text: str, what: str) -> bytes:
    """Bytes from hex text: ``05 01 09 04``, ``05010904`` or ``0x05, 0x01``."""
    tokens = re.split(r"[\s,:;]+", text.strip())
    out = bytearray()
    for tok in tokens:
        if not tok:
            continue
        tok = tok[2:] if tok.lower().startswith("0x") else tok
        if len(tok) % 2 or not re.fullmatch(r"[0-9a-fA-F]+", tok):
            raise UsageError(
                f"{what}: expected hexadecimal bytes like '05 01 09 04', found '{tok}'"
            )
        out += bytes.fromhex(tok)
    if not out:
        raise UsageError(f"{what}: expected hexadecimal bytes, found nothing")
    return bytes(out)


def read_descriptor_arg(value: str) -> bytes:
    """The descriptor from hex text, or from a file of hex text or raw bytes."""
    path = Path(value)
    try:
        is_file = path.is_file()
    except OSError:  # e.g. a long hex string is not a usable file name
        is_file = False
    if is_file:
        data = path.read_bytes()
        if not data:
            raise UsageError(f"{path}: the file is empty")
        text = _as_text(data)
        return data if text is None else parse_hex(text, str(path))
    if re.search(r"\s", value) or re.fullmatch(r"[0-9a-fA-FxX,:;]+", value):
        return parse_hex(value, "--descriptor")
    raise UsageError(f"--descriptor: no such file '{value}', and it is not hexadecimal bytes")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "hid",
        help="inspect HID report descriptors and reports",
        description="Tools for HID joysticks that misbehave.",
    )
    hs = p.add_subparsers(dest="hid_command", metavar="SUBCOMMAND")
    d = hs.add_parser(
        "decode",
        help="print a descriptor's fields and decode a report",
        description="Print the fields of a HID report descriptor and, with "
        "--report, the decoded values as one JSON object (last line).",
    )
    d.add_argument(
        "--descriptor",
        required=True,
        metavar="HEX_OR_FILE",
        help="hex bytes (spaces allowed) or a file of hex text "
        "(// # /* */ comments allowed) or raw bytes",
    )
    d.add_argument(
        "--report",
        metavar="HEX",
        help="an input report as hex bytes "
        "(with its report-ID byte when the descriptor declares report IDs)",
    )
    d.set_defaults(handler=run_decode)
    p.set_defaults(handler=lambda args: (p.print_help(), 2)[1])


def run_decode(args: argparse.Namespace) -> int:
    from experiment.devices.hid_descriptor import parse_descriptor, usage_name
    from experiment.devices.hid_report import ReportDecoder, to_json_values

    desc = parse_descriptor(read_descriptor_arg(args.descriptor))
    app = f"{usage_name(*desc.application)}" if desc.application else "none"
    ids = ", ".join(str(i) for i in desc.input_report_ids()) if desc.numbered else "none"
    print(f"application collection: {app}; report IDs: {ids}")
    for rid in desc.input_report_ids():
        print(
            f"input report{f' {rid}' if rid else ''}: {desc.report_bytes(rid)} bytes"
            + (" + 1 ID byte" if desc.numbered else "")
        )
    for f in desc.fields:
        print("  " + f.describe())
    if args.report is None:
        return 0
    report = parse_hex(args.report, "--report")
    if not desc.inputs():
        raise UsageError("--report: the descriptor declares no input report to decode")
    decoder = ReportDecoder(desc)
    values = decoder.decode(report)
    if values is None:
        raise UsageError(
            f"--report: report ID {report[0]} is not an input report of this "
            f"descriptor (input report IDs: {ids})"
        )
    _warn_length(desc, report)
    print(json.dumps(to_json_values(values)))
    return 0


def _warn_length(desc: Any, report: bytes) -> None:
    rid = report[0] if desc.numbered else 0
    want = desc.report_bytes(rid) + (1 if desc.numbered else 0)
    if len(report) < want:
        print(
            f"note: the report has {len(report)} bytes, the descriptor says {want}; "
            f"missing bytes read as zero",
            file=sys.stderr,
        )
