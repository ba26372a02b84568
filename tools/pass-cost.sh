#!/usr/bin/env bash
# A light pass's cost at 1280x720, first frame and steady state, shaderlab
# against OpenGL on the same Mesa (#42): tools/pass-cost.py in the Python
# environment tools/shadertoy-corpus.sh makes (moderngl). Prints a table.
#
#   tools/pass-cost.sh [ROUNDS]        (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
venv="target/shadertoy-venv"
if [[ ! -x "$venv/bin/python" ]]; then
    python3 -m venv "$venv"
fi
"$venv/bin/pip" install --quiet moderngl
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
cargo build --release --quiet --bin shaderlab
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$venv/bin/python" tools/pass-cost.py target/release/shaderlab "$work" "${1:-3}"
