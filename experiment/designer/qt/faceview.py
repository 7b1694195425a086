"""The live face in Qt, drawn by the same moderngl renderer as a session.

Two surfaces share the drawing code (:class:`FaceDrawing`): :class:`FaceWindow`, a
``QOpenGLWindow`` embedded with ``QWidget.createWindowContainer`` (the default: it
swaps on its own, so the rest of the window is not re-composited through OpenGL
every frame, which costs most of a frame in software OpenGL), and
:class:`FaceView`, a ``QOpenGLWidget`` (composited with the window; ``grab()``
of the whole window includes it).

moderngl attaches to the widget's current OpenGL context
(``moderngl.create_context()``); each paint binds the widget's framebuffer,
draws, and puts back the state Qt expects (no depth test, no culling, no
program or vertex array bound), since Qt composes the widgets with the same
context.
"""

from __future__ import annotations

import time

import numpy as np
from PyQt6.QtCore import pyqtSignal
from PyQt6.QtGui import QSurfaceFormat
from PyQt6.QtOpenGL import QOpenGLWindow
from PyQt6.QtOpenGLWidgets import QOpenGLWidget
from PyQt6.QtWidgets import QWidget

from experiment.face.model import FaceModel

#: The face's background (sRGB 0-1), the session window's neutral grey.
BACKGROUND = (0.46, 0.47, 0.49)


def default_format(vsync: bool = True) -> QSurfaceFormat:
    """OpenGL 3.3 core with a depth buffer; swap interval 1 paces frames at the display's rate."""
    fmt = QSurfaceFormat()
    fmt.setVersion(3, 3)
    fmt.setProfile(QSurfaceFormat.OpenGLContextProfile.CoreProfile)
    fmt.setDepthBufferSize(24)
    fmt.setSwapInterval(1 if vsync else 0)
    return fmt


class FrameCounter:
    """Frames per second over a sliding window of frame times."""

    def __init__(self, window: int = 60):
        self._times: list[float] = []
        self._window = window

    def tick(self, now: float | None = None) -> None:
        self._times.append(time.perf_counter() if now is None else now)
        del self._times[: -self._window - 1]

    @property
    def fps(self) -> float:
        if len(self._times) < 2:
            return 0.0
        span = self._times[-1] - self._times[0]
        return (len(self._times) - 1) / span if span > 0 else 0.0


class FaceDrawing:
    """The drawing shared by both surfaces; the Qt class provides the GL context."""

    def _init_face(self, face: FaceModel, title: str) -> None:
        self.setFormat(default_format())
        self._face = face
        self._pending: FaceModel | None = None
        self._renderer = None
        self.ctx = None
        self._gl = None
        self.c = np.zeros(8)
        self.title = title
        self.counter = FrameCounter()

    @property
    def face(self) -> FaceModel:
        """The face drawn now (a face given to :meth:`set_face` is drawn from the next frame)."""
        return self._face

    def set_c(self, c: np.ndarray) -> None:
        self.c = np.asarray(c, dtype=np.float64)

    def set_face(self, face: FaceModel) -> None:
        """Show a changed face (an edited expression table) from the next frame."""
        self._pending = face

    def initializeGL(self) -> None:
        import moderngl

        from experiment.face.renderer import FaceRenderer

        self.ctx = moderngl.create_context()
        self._renderer = FaceRenderer(self.ctx, self._face)

    def _swap_face(self) -> None:
        from experiment.face.renderer import FaceRenderer

        self._renderer.release()
        self._face, self._pending = self._pending, None
        self._renderer = FaceRenderer(self.ctx, self._face)

    def paintGL(self) -> None:
        if self.ctx is None:
            return
        if self._pending is not None:
            self._swap_face()
        ctx = self.ctx
        ctx.detect_framebuffer(self.defaultFramebufferObject()).use()
        ratio = self.devicePixelRatio()
        ctx.viewport = (0, 0, int(self.width() * ratio), int(self.height() * ratio))
        ctx.clear(*BACKGROUND, 1.0, depth=1.0)
        self._renderer.draw(self.c)
        self._restore_state()
        self.counter.tick()
        self.painted.emit()

    def _restore_state(self) -> None:
        import moderngl

        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        gl = self._functions()
        if gl is not None:
            gl.glUseProgram(0)
            gl.glBindVertexArray(0)
            gl.glBindBuffer(0x8892, 0)  # GL_ARRAY_BUFFER

    def _functions(self):
        """Qt's GL function table for this context (None where the driver lacks 4.1 core)."""
        if self._gl is None:
            from PyQt6.QtOpenGL import QOpenGLVersionFunctionsFactory, QOpenGLVersionProfile

            profile = QOpenGLVersionProfile()
            profile.setVersion(4, 1)
            profile.setProfile(QSurfaceFormat.OpenGLContextProfile.CoreProfile)
            try:
                self._gl = QOpenGLVersionFunctionsFactory.get(profile, self.context()) or False
            except TypeError:
                self._gl = False
        return self._gl or None

    def release(self) -> None:
        """Free the GPU objects (with the widget's context current)."""
        if self._renderer is not None and self.ctx is not None:
            self.makeCurrent()
            self._renderer.release()
            self._renderer = None
            self.doneCurrent()


class FaceView(FaceDrawing, QOpenGLWidget):
    """The face as a ``QOpenGLWidget``; ``painted`` fires after each frame."""

    painted = pyqtSignal()

    def __init__(self, face: FaceModel, title: str = "", parent=None):
        super().__init__(parent)
        self._init_face(face, title)

    def widget(self) -> QWidget:
        return self


class FaceWindow(FaceDrawing, QOpenGLWindow):
    """The face as a ``QOpenGLWindow``; :meth:`widget` is its container for layouts."""

    painted = pyqtSignal()

    def __init__(self, face: FaceModel, title: str = ""):
        super().__init__()
        self._init_face(face, title)
        self._container = QWidget.createWindowContainer(self)

    def widget(self) -> QWidget:
        return self._container
