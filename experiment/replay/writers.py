"""Where replay frames go: an MP4 (ffmpeg via imageio-ffmpeg), a GIF, or PNGs in a folder.

Files are written under a temporary name and renamed when complete, so an
interrupted replay never leaves a truncated video behind. Existing output is
refused unless ``overwrite`` is set.
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np

from experiment.files.errors import UsageError

KINDS = ("mp4", "gif", "dir")


def output_kind(text: str) -> str:
    """``mp4``, ``gif`` or ``dir`` for an ``--out`` value (a folder ends with / or exists)."""
    if text.endswith(("/", os.sep)) or Path(text).is_dir():
        return "dir"
    suffix = Path(text).suffix.lower()
    if suffix in (".mp4", ".gif"):
        return suffix[1:]
    raise UsageError(f"--out: expected FILE.mp4, FILE.gif or DIR/ (ending with /), found '{text}'")


def check_output(out: str, overwrite: bool = False) -> str:
    """The output kind; UsageError if ``out`` exists (and not ``overwrite``) or has no folder."""
    kind = output_kind(out)
    path = Path(out)
    if kind == "dir":
        old = list(path.glob("frame_*.png")) if path.is_dir() else []
        if old and not overwrite:
            raise UsageError(
                f"{path} already holds {len(old)} frame PNGs (use --overwrite to replace them)"
            )
    elif path.exists() and not overwrite:
        raise UsageError(f"{path} exists (use --overwrite to replace it)")
    if not path.absolute().parent.is_dir():
        raise UsageError(f"--out: folder {path.absolute().parent} does not exist")
    return kind


class FileWriter:
    """An MP4 or GIF written through imageio to ``NAME.partial.EXT``, renamed on close."""

    def __init__(self, path: Path, fps: float, overwrite: bool):
        import imageio.v2 as iio

        check_output(str(path), overwrite)
        self.path = path
        self._tmp = path.with_name(f"{path.stem}.partial{path.suffix}")
        if path.suffix.lower() == ".mp4":
            self._writer = iio.get_writer(
                self._tmp,
                format="FFMPEG",
                mode="I",
                fps=fps,
                codec="libx264",
                quality=8,
                pixelformat="yuv420p",
                macro_block_size=2,
                ffmpeg_log_level="error",
            )
        else:
            self._writer = iio.get_writer(self._tmp, mode="I", duration=1000.0 / fps, loop=0)

    def append(self, image: np.ndarray, time: float, frame: int) -> None:
        self._writer.append_data(image)

    def close(self) -> None:
        self._writer.close()
        os.replace(self._tmp, self.path)

    def abort(self) -> None:
        try:
            self._writer.close()
        finally:
            self._tmp.unlink(missing_ok=True)


class DirWriter:
    """``frame_000000.png``… plus ``index.csv`` (video frame → recorded frame and flip time)."""

    def __init__(self, folder: Path, fps: float, overwrite: bool):
        check_output(f"{folder}/", overwrite)
        folder.mkdir(exist_ok=True)
        for path in folder.glob("frame_*.png"):
            path.unlink()
        self.path = folder
        self.fps = fps
        self._rows: list[tuple] = []

    def append(self, image: np.ndarray, time: float, frame: int) -> None:
        import imageio.v3 as iio

        k = len(self._rows)
        iio.imwrite(self.path / f"frame_{k:06d}.png", image, compress_level=1)
        self._rows.append((k, f"{k / self.fps:.6f}", frame, f"{time:.6f}"))

    def close(self) -> None:
        with open(self.path / "index.csv", "w", newline="", encoding="utf-8") as fh:
            out = csv.writer(fh)
            out.writerow(("video_frame", "video_time", "frame", "time"))
            out.writerows(self._rows)

    def abort(self) -> None:
        self.close()


def open_writer(out: str, fps: float, overwrite: bool = False) -> FileWriter | DirWriter:
    """The writer for an ``--out`` value."""
    if output_kind(out) == "dir":
        return DirWriter(Path(out), fps, overwrite)
    return FileWriter(Path(out), fps, overwrite)
