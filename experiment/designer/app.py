"""Starting the design window: the Qt application, the input source, the face."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from experiment.designer.pointer import PointerSource
from experiment.designer.session import Designer
from experiment.devices.sample import AxisSource, Clock

if TYPE_CHECKING:  # Qt is imported when the window is built
    from PyQt6.QtWidgets import QApplication

    from experiment.designer.qt.window import DesignerWindow


@dataclass(frozen=True)
class AppOptions:
    """What ``padlab design`` was asked for."""

    profile: str = "neutral"
    face: str = "default"
    input: str = "mouse"
    compare: str | None = None
    expressions: Path | None = None
    size: int = 256
    mesh_mm: float | None = None
    frames: int | None = None
    screenshot: Path | None = None
    surface: str = "window"
    calibration: Path | None = None


def qt_application() -> QApplication:
    """The running QApplication, or a new one (OpenGL 3.3 core as the default format)."""
    from PyQt6.QtGui import QSurfaceFormat
    from PyQt6.QtWidgets import QApplication

    from experiment.designer.qt.faceview import default_format

    running = QApplication.instance()
    if running is None:
        QSurfaceFormat.setDefaultFormat(default_format())
        return QApplication(sys.argv[:1])
    if not isinstance(running, QApplication):
        raise RuntimeError("a QCoreApplication is running; the designer needs a QApplication")
    return running


def close_application() -> None:
    """Delete the QApplication, closing Qt's X connection (before a virtual display stops:
    Qt exits with status 1 when its display goes away under it)."""
    from PyQt6 import sip
    from PyQt6.QtWidgets import QApplication

    running = QApplication.instance()
    if running is not None:
        QApplication.closeAllWindows()
        running.processEvents()
        sip.delete(running)


def open_input(
    spec: str, clock: Clock, calibration: Path | None = None
) -> tuple[AxisSource, PointerSource | None]:
    """(source, pointer): the designer's pointer for ``mouse``, else the device factory's."""
    if spec == "mouse":
        pointer = PointerSource(clock)
        return pointer, pointer
    from experiment.devices.calibration import load_calibration
    from experiment.devices.factory import open_source

    cal = load_calibration(calibration) if calibration is not None else None
    return open_source(spec, clock=clock, calibration=cal), None


#: The face's mesh spacing when OpenGL renders in software and ``--mesh-mm`` is not given:
#: the session's reduced mesh (measured at 256 px on the 2-core box: 21 frames/s with the
#: face's own 3 mm mesh, 37 frames/s with 6 mm).
SOFTWARE_MESH_MM = 6.0


def software_gl_elsewhere() -> bool:
    """Whether OpenGL renders in software here, asked of a headless context in a child
    process (an EGL context made in this one would leave Qt's GLX context unable to
    become current). True when it cannot tell: the mesh that holds the frame rate anywhere.
    """
    import subprocess
    import sys

    probe = "from experiment.replay.render import software_gl; print(int(software_gl()))"
    try:
        done = subprocess.run(
            [sys.executable, "-c", probe], capture_output=True, text=True, timeout=30, check=False
        )
    except (OSError, subprocess.TimeoutExpired):
        return True
    return done.stdout.strip() != "0"


def mesh_mm(
    asked: float | None, software: Callable[[], bool] = software_gl_elsewhere
) -> float | None:
    """``asked`` if given; else the coarse mesh on software OpenGL, the face's own on a GPU."""
    if asked is not None:
        return asked
    return SOFTWARE_MESH_MM if software() else None


def build_window(opts: AppOptions) -> DesignerWindow:
    """The designer, its window and the started source, ready to show."""
    from experiment.designer.qt.window import DesignerWindow
    from experiment.face import load_face

    app = qt_application()
    screen = app.primaryScreen()
    fps = screen.refreshRate() if screen is not None and screen.refreshRate() > 1 else 60.0
    designer = Designer.open(opts.profile, opts.expressions, fps=round(fps, 2))
    if opts.compare:
        designer.compare(opts.compare)
    face = load_face(opts.face, resolution_mm=mesh_mm(opts.mesh_mm), expressions=opts.expressions)
    t0 = time.perf_counter()
    source, pointer = open_input(opts.input, lambda: time.perf_counter() - t0, opts.calibration)
    source.start()
    window = DesignerWindow(
        designer, face, source, face_size=opts.size, pointer=pointer, surface=opts.surface
    )
    if opts.compare:
        window.compare_box.setCurrentText(opts.compare)
        window._changed("compare")
    return window


def run_app(opts: AppOptions) -> int:
    """Show the window until it is closed (or for ``opts.frames`` frames)."""
    app = qt_application()
    window = build_window(opts)
    window.show()
    if opts.frames:
        _quit_after(app, window, opts.frames, opts.screenshot)
    try:
        app.exec()
    finally:
        window.source.stop()
        window.discard()
    return 0


@dataclass
class _Measured:
    """Where the measured frames began: frame count, wall clock and CPU time."""

    frames: int | None = None
    t: float = 0.0
    cpu: float = 0.0


def _quit_after(
    app: QApplication, window: DesignerWindow, frames: int, screenshot: Path | None
) -> None:
    from PyQt6.QtCore import QTimer

    start = _Measured()

    def finish() -> None:
        if screenshot is not None:
            window.screenshot().save(str(screenshot))
            print(f"wrote {screenshot}")
        window.close()
        app.quit()

    def check() -> None:
        if start.frames is None and window.frames >= 10:  # let the first frames settle
            start.frames, start.t = window.frames, time.perf_counter()
            start.cpu = time.process_time()
        if start.frames is not None and window.frames - start.frames >= frames:
            n = window.frames - start.frames
            rate = n / (time.perf_counter() - start.t)
            cpu = (time.process_time() - start.cpu) / n * 1000
            # CPU time (all threads, software OpenGL's included) is what a busy machine
            # cannot hide: on an idle one the frame rate is about cores / CPU per frame
            print(
                f"padlab design: {n} frames at {rate:.1f} frames/s, {cpu:.1f} ms CPU per "
                f"frame (face {window.faces[0].width()} px, {type(window.faces[0]).__name__})"
            )
            window.faces[0].painted.disconnect(check)
            QTimer.singleShot(0, finish)  # not from inside a paint

    window.faces[0].painted.connect(check)
