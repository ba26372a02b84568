#!/usr/bin/env bash
# The figures every speed goal waits for, on whatever adapter this machine
# has, in one Markdown report named after it:
#   - the bloom bench at 1920x1080 and 3840x2160 (every method: time, copies,
#     × the seed, error against the f64 reference; the goals it checks);
#   - the editor benchmark (a camera change on bloom.ron, the bloom-gaussian
#     drag while its chain renders over several UI frames), through kittest
#     and in a real window beside egui's demo (tools/editor-frames.sh);
#   - the stress suite;
#   - the out-of-memory probe (textures allocated until wgpu refuses one,
#     then the editor's and `render`'s refusal of a larger size);
#   - the GPU time of each shared Shadertoy shader and of presets/shadertoy.ron
#     at 1280x720 (no Python: the comparison with OpenGL and wgpu-shadertoy is
#     tools/shadertoy-corpus.sh's, which installs what it needs).
#
# Usage: tools/gpu-figures.sh [--quick] [-o REPORT.md]
#   --quick  small sizes (320x180, 640x360), 3 frames, the probe capped at
#            2 GiB: a few minutes on a software adapter, to know it works.
# Where cargo is present the release binaries are built first; elsewhere
# (a lent machine without a toolchain) the ones already in target/release
# are used: SHADERLAB_BIN, EDITOR_BENCH_BIN and OOM_BENCH_BIN name others.
set -uo pipefail
cd "$(dirname "$0")/.."

quick=0
report=""
while (($#)); do
    case "$1" in
        --quick) quick=1 ;;
        -o) report="$2"; shift ;;
        *) echo "usage: $0 [--quick] [-o REPORT.md]" >&2; exit 2 ;;
    esac
    shift
done

if ((quick)); then
    sizes=(--size 320x180 --size 640x360)
    frames=3
    probe_cap=(--cap-gib 2)
else
    sizes=(--size 1920x1080 --size 3840x2160)
    frames=10
    probe_cap=()
fi

if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
    export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/shaderlab-xdg-$(id -u)"
    mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi

if command -v cargo >/dev/null; then
    echo "building the release binary and benchmarks" >&2
    cargo build --release --locked --bin shaderlab --bench editor --bench out_of_memory >&2 || exit 1
fi

# The newest executable a bench target built.
bench_binary() {
    find target/release/deps -maxdepth 1 -type f -executable -name "$1-*" -printf '%T@ %p\n' 2>/dev/null |
        sort -rn | head -1 | cut -d' ' -f2-
}
shaderlab="${SHADERLAB_BIN:-target/release/shaderlab}"
editor_bench="${EDITOR_BENCH_BIN:-$(bench_binary editor)}"
oom_bench="${OOM_BENCH_BIN:-$(bench_binary out_of_memory)}"
[ -x "$shaderlab" ] || { echo "error: no shaderlab binary at $shaderlab (build it, or set SHADERLAB_BIN)" >&2; exit 1; }
export SHADERLAB_BIN="$shaderlab"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
adapter=$("$shaderlab" render presets/phong.ron -o "$scratch/adapter.png" --size 16x16 --json |
    sed -n 's/.*"adapter":"\([^"]*\)".*/\1/p')
[ -n "$adapter" ] || { echo "error: no adapter could render (see the message above)" >&2; exit 1; }
slug=$(echo "$adapter" | tr -c 'A-Za-z0-9\n' '-' | tr -s '-' | sed 's/^-//; s/-$//' | tr 'A-Z' 'a-z')
[ -n "$report" ] || report="figures/gpu-figures-$slug$([ $quick = 1 ] && echo -quick).md"
mkdir -p "$(dirname "$report")"

{
    echo "# GPU figures: $adapter"
    echo
    echo "- date: $(date -u +%Y-%m-%d), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
    echo "- adapter: $adapter"
    echo "- machine: $(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1), $(free -g | awk '/Mem:/ {print $2}') GiB"
    echo "- mode: $([ $quick = 1 ] && echo "quick (small sizes; the sizes of the goals need a full run)" || echo full)"
    echo "- command: \`tools/gpu-figures.sh$([ $quick = 1 ] && echo " --quick")\`"
} >"$report"

failures=0
# section TITLE COMMAND...: runs the command, its output in a code block, its time and status.
section() {
    local title="$1"
    shift
    echo "running: $title" >&2
    local started=$SECONDS
    "$@" >"$scratch/out" 2>&1
    local status=$?
    {
        echo
        echo "## $title"
        echo
        echo "\`$*\` — $((SECONDS - started)) s, exit $status"
        echo
        echo '```'
        cat "$scratch/out"
        echo '```'
    } >>"$report"
    ((status == 0)) || failures=$((failures + 1))
}

section "Bloom bench" "$shaderlab" bench "${sizes[@]}" --frames "$frames"
if [ -n "$editor_bench" ]; then
    section "Editor (egui_kittest harness)" "$editor_bench"
else
    echo -e "\n## Editor\n\nskipped: no editor bench binary (build it with cargo, or set EDITOR_BENCH_BIN)" >>"$report"
fi
if command -v xvfb-run >/dev/null || [ -n "${DISPLAY:-}" ]; then
    if ((quick)); then window=(--frames 30 --presets bloom.ron); else window=(--frames 300); fi
    section "Editor in a real window, beside egui's demo" tools/editor-frames.sh "${window[@]}" -o "$scratch/editor-frames.md"
else
    echo -e "\n## Editor in a real window\n\nskipped: no X server (install xvfb)" >>"$report"
fi
section "Stress suite" "$shaderlab" stress
if [ -n "$oom_bench" ]; then
    section "Out-of-memory probe" "$oom_bench" "${probe_cap[@]}"
else
    echo -e "\n## Out-of-memory probe\n\nskipped: no probe binary (build it with cargo, or set OOM_BENCH_BIN)" >>"$report"
fi
# shadertoy_times SIZE: GPU time of each shared Shadertoy JSON (imported) and
# of the bundled example at SIZE, t = 1 s, from the passes' timestamps.
shadertoy_times() {
    local size=$1 dir="$scratch/shadertoy" name out ms
    mkdir -p "$dir"
    cp -r "$shared_shadertoy/textures" "$dir/" 2>/dev/null
    for json in "$shared_shadertoy"/json/*.json presets/shadertoy.ron; do
        name=$(basename "$json" | sed 's/\.[a-z]*$//')
        local preset="$json"
        if [[ $json == *.json ]]; then
            cp "$json" "$dir/"
            "$shaderlab" import "$dir/$name.json" -o "$dir/$name" >/dev/null 2>&1 || { echo "$name: not imported"; continue; }
            preset="$dir/$name/preset.ron"
        fi
        if out=$("$shaderlab" render "$preset" -o "$dir/$name.png" --size "$size" --time 1 --json 2>/dev/null); then
            ms=$(echo "$out" | grep -o '"ms":[0-9.]*' | cut -d: -f2 | awk '{s += $1} END {printf "%.2f", s}')
            echo "$name: $ms ms ($(awk -v ms="$ms" 'BEGIN {if (ms > 0) printf "%.1f", 1000 / ms; else print "?"}') frames/s)"
        else
            echo "$name: does not render"
        fi
    done
}
shared_shadertoy="../shared/shadertoy"
if [ -d "$shared_shadertoy/json" ]; then
    if ((quick)); then shadertoy_size=320x180; else shadertoy_size=1280x720; fi
    section "Shadertoy sample, GPU time at $shadertoy_size" shadertoy_times "$shadertoy_size"
else
    echo -e "\n## Shadertoy sample\n\nskipped: $shared_shadertoy/json is not beside this checkout" >>"$report"
fi

echo "report: $report ($failures section(s) failed)" >&2
((failures == 0))
