#!/usr/bin/env bash
# Installs the Debian packages fractalview needs, when run as root and they are missing.
#   headless: Python's venv, EGL and Mesa (llvmpipe) for rendering without a display
#   window:   the X and GL libraries GLFW opens for the explorer's window
#   test:     headless + window + Xvfb and xdotool for the end-to-end tests of the explorer
# Not root: it prints what is missing and carries on (install those yourself).
set -euo pipefail
set_name=${1:-test}
headless=(python3 python3-venv libegl1 libegl-mesa0 libgl1-mesa-dri libgles2)
window=(libgl1 libglx-mesa0 libx11-6 libxrandr2 libxinerama1 libxcursor1 libxi6 libxxf86vm1)
case "$set_name" in
  headless) wanted=("${headless[@]}") ;;
  window) wanted=("${headless[@]}" "${window[@]}") ;;
  test) wanted=("${headless[@]}" "${window[@]}" xvfb xauth xdotool) ;;
  *) echo "usage: $0 [headless|window|test]" >&2; exit 2 ;;
esac
command -v dpkg-query >/dev/null || { echo "not a Debian system: install EGL/Mesa and python3-venv yourself"; exit 0; }
missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "ok installed" || missing+=("$pkg")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "fractalview needs these Debian packages (run as root: apt-get install ${missing[*]})" >&2
  exit 0
fi
echo "installing: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
