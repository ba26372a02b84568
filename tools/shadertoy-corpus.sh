#!/usr/bin/env bash
# The Shadertoy sample of ../shared/shadertoy/ (shaders people published;
# not the project's) rendered by shaderlab, by OpenGL on Mesa (moderngl on
# EGL, the reference) and by pygfx's wgpu-shadertoy, each compared with
# OpenGL by FLIP, with frames per second: tools/shadertoy_corpus.py, in a
# Python environment this script makes in target/shadertoy-venv (moderngl,
# numpy, pillow; wgpu-shadertoy with wgpu 0.23.0 and glfw, its pinned peer — left
# out, and said so in the report, where it cannot be installed).
#
# Usage: tools/shadertoy-corpus.sh [-o REPORT.md] [sample] [more]
#   (default figures/shadertoy-corpus.md, both sets; the report is rewritten after
#   each shader, so a run cut short leaves what it measured)
set -euo pipefail
cd "$(dirname "$0")/.."

report="figures/shadertoy-corpus.md"
sets=()
while (($#)); do
    case "$1" in
        -o) report="$2"; shift ;;
        sample|more) sets+=("$1") ;;
        *) echo "usage: $0 [-o REPORT.md] [sample] [more]" >&2; exit 2 ;;
    esac
    shift
done
sample="../shared/shadertoy"
if [[ ! -d "$sample/json" ]]; then
    echo "$0: $sample/json is not beside this checkout: nothing to measure" >&2
    exit 1
fi

venv="target/shadertoy-venv"
if [[ ! -x "$venv/bin/python" ]]; then
    python3 -m venv "$venv"
fi
"$venv/bin/pip" install --quiet moderngl numpy pillow
if ! "$venv/bin/python" -c "import wgpu_shadertoy" 2>/dev/null; then
    # glfw: wgpu-py looks for a GUI backend even for its offscreen canvas.
    "$venv/bin/pip" install --quiet "wgpu==0.23.0" wgpu-shadertoy glfw \
        || echo "$0: wgpu-shadertoy could not be installed; the report leaves it out" >&2
fi

export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
cargo build --release --quiet --bin shaderlab
mkdir -p "$(dirname "$report")"
"$venv/bin/python" tools/shadertoy_corpus.py target/release/shaderlab "$sample" target/shadertoy-corpus "$report" "${sets[@]}"
