"""The font every participant-facing and rendered text uses: DejaVu Sans.

DejaVu Sans covers Latin-1 and Latin Extended (é, ß, ő, ł, ...), so localised
protocols and agent names such as "Chloé-2" are drawn with every glyph.
:func:`text_font` looks for it, first match wins:

1. the file named by the ``PADLAB_FONT`` environment variable;
2. the system's DejaVu Sans (Debian/Ubuntu package ``fonts-dejavu-core``,
   installed by ``scripts/system-deps.sh``; Fedora, macOS and Windows paths);
3. the copy matplotlib ships (matplotlib is a PADlab dependency).

When none is found it returns None and callers fall back to their toolkit's
default font (which may lack accented glyphs); :func:`font_note` says so.
"""

from __future__ import annotations

import os
from pathlib import Path

FAMILY = "DejaVu Sans"
FILE = "DejaVuSans.ttf"
SYSTEM_DIRS: tuple[str, ...] = (
    "/usr/share/fonts/truetype/dejavu",  # Debian, Ubuntu (fonts-dejavu-core)
    "/usr/share/fonts/dejavu-sans-fonts",  # Fedora
    "/usr/share/fonts/dejavu",  # Arch, Alpine
    "/usr/share/fonts/TTF",
    "/Library/Fonts",
    "~/Library/Fonts",
    "C:/Windows/Fonts",
)


def text_font() -> Path | None:
    """The DejaVu Sans file to use, or None (see the module's docstring)."""
    given = os.environ.get("PADLAB_FONT")
    if given:
        path = Path(given).expanduser()
        return path if path.is_file() else None
    for folder in SYSTEM_DIRS:
        path = Path(folder).expanduser() / FILE
        if path.is_file():
            return path
    return _matplotlib_copy()


def _matplotlib_copy() -> Path | None:
    try:
        import matplotlib
    except ImportError:
        return None
    path = Path(matplotlib.get_data_path()) / "fonts" / "ttf" / FILE
    return path if path.is_file() else None


def font_note() -> str | None:
    """A warning line when no DejaVu Sans was found (None when one was)."""
    if text_font() is not None:
        return None
    wanted = os.environ.get("PADLAB_FONT")
    if wanted:
        return f"PADLAB_FONT={wanted} is not a font file; texts use the default font"
    return (
        "DejaVu Sans not found (install fonts-dejavu-core, or set PADLAB_FONT to a .ttf): "
        "texts use the default font, which may lack accented letters"
    )
