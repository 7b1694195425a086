"""The screenshots in ``docs/designer.md``: ``python -m experiment.designer.screenshots [DIR]``.

Each shot scripts the designer (no mouse needed), runs the live model for a
second of frames and saves the window, faces included, as ``designer-*.png``.
Needs a display (a virtual one is started when there is none).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from experiment.designer.app import AppOptions, build_window, close_application, qt_application

if TYPE_CHECKING:
    from PyQt6.QtWidgets import QApplication

    from experiment.designer.qt.window import DesignerWindow

SIZE = (1240, 700)


def _settle(
    window: DesignerWindow, app: QApplication, m: tuple[float, float, float], frames: int = 60
) -> None:
    pointer = window.pad.pointer
    if pointer is None:
        raise RuntimeError("the screenshots move the designer's own pointer (input 'mouse')")
    pointer.move(m[0], m[1])
    pointer.set_z(m[2])
    for _ in range(frames):
        window.tick(1 / 60)
    window._views_at = 0.0
    window.tick(1 / 60)
    window._apply_tables()
    for _ in range(3):
        for view in window.faces:
            view.update()
        app.processEvents()
        time.sleep(0.05)


def _save(window: DesignerWindow, out: Path) -> Path:
    window.status.setText("scripted: python -m experiment.designer.screenshots")
    window.screenshot().save(str(out))
    print(f"wrote {out}")
    return out


def shoot(folder: Path) -> list[Path]:
    app = qt_application()
    out: list[Path] = []
    window = build_window(AppOptions(profile="high_expressivity", size=256))
    window.resize(*SIZE)
    window.show()
    d = window.designer
    d.insert_point("joy", 0.55)
    d.drag_point("joy", 2, 0.55, 0.55)
    d.drag_point("joy", 1, 0.1, 0.95)
    d.set_rate("joy", "dec", 0.12)
    _settle(window, app, (0.55, 0.45, 0.5))
    out.append(_save(window, folder / "designer-profile.png"))
    window.discard()

    window = build_window(AppOptions(profile="negative", compare="positive", size=256))
    window.resize(*SIZE)
    window.show()
    window.profile_panel.set_emotion("joy")
    _settle(window, app, (0.9, 0.8, 0.8), frames=40)
    out.append(_save(window, folder / "designer-compare.png"))
    window.discard()

    window = build_window(AppOptions(profile="neutral", size=256))
    window.resize(*SIZE)
    window.show()
    window.tabs.setCurrentWidget(window.expression_panel)
    window.expression_panel.emotion_box.setCurrentText("reproach")
    window.designer.set_fap("reproach", 12, 120, mirrored=False)
    window.expression_panel.refresh()
    _settle(window, app, (-0.6, 0.3, 0.6), frames=5)
    out.append(_save(window, folder / "designer-expression.png"))
    window.discard()
    return out


def main(argv: list[str]) -> int:
    from experiment.virtual_display import virtual_display

    folder = Path(argv[0]) if argv else Path("docs/img")
    folder.mkdir(parents=True, exist_ok=True)
    with virtual_display((1400, 900)) as display:
        shoot(folder)
        if display.started:
            close_application()
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main(sys.argv[1:]))
