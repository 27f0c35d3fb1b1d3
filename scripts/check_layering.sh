#!/usr/bin/env bash
# Configures the libraries alone in a scratch folder: cmake/ModuleLayering.cmake stops the
# configure, naming the file, the include and the rule, if an #include breaks the module graph.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake -S "$here" -B "$scratch" -DMSK_BUILD_TESTS=OFF -DMSK_BUILD_APPS=OFF -DMSK_BUILD_BENCHMARKS=OFF > "$scratch/log" 2>&1 || { grep -B1 -A4 "layering:" "$scratch/log" || cat "$scratch/log"; exit 1; }
