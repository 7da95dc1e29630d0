#!/usr/bin/env bash
# Makes sure a Vulkan driver is present. As root on Debian/Ubuntu it installs Mesa's software
# driver (lavapipe); otherwise it prints exactly what to install and fails.
# Also installs xvfb (the viewer's window test runs under xvfb-run) when it is missing.
set -eu
has_icd() {
  ls /usr/share/vulkan/icd.d/*.json /etc/vulkan/icd.d/*.json 2>/dev/null | grep -q . &&
    { ldconfig -p 2>/dev/null | grep -q 'libvulkan.so.1' || ls /usr/lib/*/libvulkan.so.1 >/dev/null 2>&1; }
}
has_xvfb() { command -v xvfb-run >/dev/null 2>&1; }
if has_icd && has_xvfb; then
  exit 0
fi
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  echo "Installing mesa-vulkan-drivers (lavapipe) and xvfb..." >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q >&2
  apt-get install -y -q mesa-vulkan-drivers libvulkan1 xvfb xauth >&2
  has_icd && exit 0
fi
if has_icd; then
  echo "xvfb-run not found: the viewer's window test is skipped (CI fails it). Install: sudo apt-get install xvfb xauth" >&2
  exit 0
fi
cat >&2 <<'MSG'
No Vulkan driver found. Install one, e.g. on Debian/Ubuntu:
    sudo apt-get install mesa-vulkan-drivers libvulkan1
(Mesa's lavapipe runs everything on the CPU; a GPU vendor driver works too.)
MSG
exit 2
