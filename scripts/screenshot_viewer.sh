#!/usr/bin/env bash
# Saves a still of a msk-view page (viewer.html) as Debian's headless Chromium draws it:
#   scripts/screenshot_viewer.sh VIEWER.html OUT.png [FRACTION_OF_TRIAL] [WIDTHxHEIGHT]
# WebGL runs on SwiftShader (no GPU needed). Prints the page's own check line: how many sampled
# pixels differ from the background, the muscles it colours, and the script errors it saw.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: scripts/screenshot_viewer.sh VIEWER.html OUT.png [FRACTION] [WIDTHxHEIGHT]" >&2; exit 2; }
page="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
out="$2"
at="${3:-0.5}"
size="${4:-1280x800}"
[ -f "$page" ] || { echo "screenshot_viewer: error: $1: no such page" >&2; exit 2; }
profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader --disable-quic --no-first-run
  --disable-background-networking --disable-component-update --disable-sync "--user-data-dir=$profile"
  "--window-size=${size/x/,}" --virtual-time-budget=20000)
# One run both saves the still and dumps the page (its status line). The page draws a still once
# and then idles, so the virtual-time budget passes in moments, not in real time.
status=$(timeout 180 chromium "${flags[@]}" --screenshot="$out" --dump-dom "file://$page?t=$at" 2>/dev/null | grep -o 'data-state="[a-z]*">[^<]*' || true)
echo "screenshot_viewer: $out (${status#*>})" >&2
