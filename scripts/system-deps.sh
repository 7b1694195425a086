#!/usr/bin/env bash
# Install the system packages PADlab needs on a headless Debian/Ubuntu machine:
# a virtual X display (Xvfb), Mesa's software OpenGL/EGL, the X libraries
# Qt's window needs (padlab design) and the DejaVu fonts (every Latin-1 /
# Latin Extended glyph for localised texts). As root it
# installs what is missing; otherwise it prints the command to run.
set -euo pipefail
PKGS=(xvfb xauth libgl1-mesa-dri libegl1 libegl-mesa0 libgl1 libglx-mesa0 libglu1-mesa libxkbcommon-x11-0
      # Qt's xcb platform plugin (padlab design)
      libxcb-cursor0 libxcb-icccm4 libxcb-image0 libxcb-keysyms1 libxcb-randr0 libxcb-render-util0
      libxcb-shape0 libxcb-sync1 libxcb-xfixes0 libxcb-xkb1 libdbus-1-3 libfontconfig1
      fonts-dejavu-core)
if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "system-deps: not a Debian-like system; install Xvfb and Mesa OpenGL/EGL yourself" >&2
  exit 0
fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "system-deps: missing system packages: ${missing[*]}" >&2
  echo "system-deps: run: sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
echo "system-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
