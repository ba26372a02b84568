#!/usr/bin/env bash
# The editor's UI frames in a real eframe window, as users run it, beside
# egui's own demo in the same kind of window on the same X server (the floor
# of painting a full egui UI on this adapter). Each run is
# `shaderlab --frame-stats` (or the demo's twin), which records UI frames
# once the first pictures are on screen and splits each into the editor's
# update (by panel), egui's work after it, and the drawing.
#
# Measured, one Markdown table:
#   - egui's demo, idle, before each preset and before the scenarios: this
#     machine's frame drifts by ±15 ms over a run, so each row is compared
#     with the demo recorded just before it, and the floor the summary
#     names is the median of them all;
#   - every bundled preset, nothing changing, viewport and inspector in front;
#   - bloom.ron: camera steps (how long a change takes to reach the screen,
#     against the demo's frame + the chain's own GPU time + 15 ms), a camera
#     drag of the pointer, a slider drag;
#   - bloom-gaussian.ron (about a second of GPU a frame here): a camera drag
#     while its chain renders over several UI frames.
#
# Usage: tools/editor-frames.sh [--frames N] [--presets "a.ron b.ron"] [-o REPORT.md]
# Runs itself under xvfb-run (1600x1000) when no DISPLAY is set.
set -uo pipefail
cd "$(dirname "$0")/.."

frames=300
presets=""
report="figures/editor-frames.md"
while (($#)); do
    case "$1" in
        --frames) frames="$2"; shift ;;
        --presets) presets="$2"; shift ;;
        -o) report="$2"; shift ;;
        *) echo "usage: $0 [--frames N] [--presets \"a.ron b.ron\"] [-o REPORT.md]" >&2; exit 2 ;;
    esac
    shift
done
[ -n "$presets" ] || presets=$(cd presets && ls *.ron | tr '\n' ' ')

if [ -z "${DISPLAY:-}" ]; then
    exec xvfb-run -a -s "-screen 0 1600x1000x24" "$0" --frames "$frames" --presets "$presets" -o "$report"
fi
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
    export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/shaderlab-xdg-$(id -u)"
    mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi
if command -v cargo >/dev/null; then
    # One build of both, so that their features unify and shaderlab is built once.
    cargo build --release --locked -p shaderlab -p egui-demo-window --bins >&2 || exit 1
fi
shaderlab="${SHADERLAB_BIN:-target/release/shaderlab}"
demo="${EGUI_DEMO_BIN:-target/release/egui-demo-window}"

runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT
failures=0
demos=0
# record NAME ARGS...: one recording into $runs/NAME.json, noted beside the demo recorded last.
record() {
    local name="$1"
    shift
    echo "$name demo.$demos" >>"$runs/floors.txt"
    echo "recording: $name" >&2
    if ! "$@" >"$runs/$name.log" 2>&1; then
        echo "  failed: $(grep -m1 '^error' "$runs/$name.log")" >&2
        failures=$((failures + 1))
    fi
}

# demo: the floor once more, for the recordings after it.
demo() {
    demos=$((demos + 1))
    record "demo.$demos" "$demo" "$runs/demo.$demos.json" "$frames"
}
for preset in $presets; do
    demo
    for tab in viewport inspector; do
        record "${preset%.ron}.idle.$tab" "$shaderlab" --preset "presets/$preset" --frame-stats "$runs/${preset%.ron}.idle.$tab.json" \
            --frame-stats-frames "$frames" --frame-stats-tab "$tab"
    done
done
demo
for scenario in camera-steps camera-drag slider-drag; do
    record "bloom.$scenario" "$shaderlab" --preset presets/bloom.ron --frame-stats "$runs/bloom.$scenario.json" \
        --frame-stats-frames "$frames" --frame-stats-scenario "$scenario"
done
record bloom-gaussian.camera-drag "$shaderlab" --preset presets/bloom-gaussian.ron \
    --frame-stats "$runs/bloom-gaussian.camera-drag.json" --frame-stats-frames "$frames" --frame-stats-scenario camera-drag
# The chain's own GPU time: bloom.ron rendered on its own, the passes' timestamps summed, median of 5 frames.
for frame in 1 2 3 4 5; do
    "$shaderlab" render presets/bloom.ron -o "$runs/chain.png" --frames "$((frame + 2))" --json
done >"$runs/chain.jsonl" 2>/dev/null

mkdir -p "$(dirname "$report")"
python3 - "$runs" "$report" "$frames" "$(git rev-parse --short HEAD 2>/dev/null || echo unknown)" <<'PY'
import glob, json, os, statistics, sys, datetime
runs, report, frames, commit = sys.argv[1:5]
def load(name):
    path = os.path.join(runs, name + ".json")
    return json.load(open(path)) if os.path.exists(path) else None
demos = [d for d in (load(os.path.basename(p)[:-5]) for p in sorted(glob.glob(os.path.join(runs, "demo.*.json")))) if d]
demo = demos[0] if demos else None
# Each recording's own floor: the demo recorded just before it.
floor_of = dict(line.split() for line in open(os.path.join(runs, "floors.txt")) if line.strip())
def own_floor(name):
    data = load(floor_of.get(name, ""))
    return data["median_ms"] if data else None
chain = [sum(p.get("ms") or 0 for p in json.loads(line)["passes"]) for line in open(os.path.join(runs, "chain.jsonl")) if line.strip()]
chain_ms = statistics.median(chain) if chain else None
floor = statistics.median(d["median_ms"] for d in demos) if demos else None
lines = [
    f"# The editor's UI frames in a real window",
    "",
    f"- date: {datetime.date.today()}, commit {commit}; adapter: {demo['adapter'] if demo else '?'}; window {demo['window'] if demo else '?'} points under Xvfb 1600x1000",
    f"- {frames} UI frames a run, repainting every frame; release build; `tools/editor-frames.sh --frames {frames}`",
    "- frame: start of one update to the next; update: the editor's `ui`; egui: eframe's CPU time after the update (tessellation, encoding); drawing: the rest (acquire, submit, present)",
    "",
    f"- egui's demo recorded {len(demos)} times, once before each preset and before the scenarios: median frames " + ", ".join(f"{d['median_ms']:.1f}" for d in demos) + " ms; each row's \"− demo\" is against the one recorded just before it",
    "",
    "| run | median frame ms | − demo | update | egui | drawing | largest update parts |",
    "|---|---|---|---|---|---|---|",
]
def row(label, data, base):
    if data is None:
        return f"| {label} | failed | | | | | |"
    parts = data["median_parts"]
    update_parts = sorted(((ms, name) for name, ms in parts.items() if name not in ("egui", "drawing")), reverse=True)[:3]
    delta = f"{data['median_ms'] - base:+.1f}" if base is not None else ""
    return "| {} | {:.1f} | {} | {:.1f} | {:.1f} | {:.1f} | {} |".format(
        label, data["median_ms"], delta, data["median_update_ms"], parts.get("egui", 0), parts.get("drawing", 0),
        ", ".join(f"{name} {ms:.1f}" for ms, name in update_parts))
if demo:
    lines.append(row("egui's demo (the floor: the median of its recordings)", {**demo, "median_ms": floor}, floor))
for path in sorted(glob.glob(os.path.join(runs, "*.idle.*.json"))):
    name = os.path.basename(path)[:-5]
    preset, _, tab = name.split(".")
    lines.append(row(f"`{preset}.ron` idle, {tab}", load(name), own_floor(name)))
for scenario in ("camera-steps", "camera-drag", "slider-drag"):
    lines.append(row(f"`bloom.ron` {scenario}", load("bloom." + scenario), own_floor("bloom." + scenario)))
lines.append(row("`bloom-gaussian.ron` camera-drag", load("bloom-gaussian.camera-drag"), own_floor("bloom-gaussian.camera-drag")))
lines.append("")
idle = [load(os.path.basename(p)[:-5]) for p in glob.glob(os.path.join(runs, "*.idle.*.json"))]
idle = [d for d in idle if d]
if idle:
    worst = max(idle, key=lambda d: d["median_update_ms"])
    lines.append(f"- idle, every preset and tab: median update at most {worst['median_update_ms']:.1f} ms ({worst['subject']}, {worst['tab']}); goal ≤ 5 ms")
    names = [os.path.basename(p)[:-5] for p in glob.glob(os.path.join(runs, "*.idle.*.json"))]
    over = [(load(n)["median_ms"] - own_floor(n), n) for n in names if load(n) and own_floor(n) is not None]
    if over:
        excess, name = max(over)
        within = sum(1 for e, _ in over if e <= 15)
        lines.append(f"- idle frame: {within} of {len(over)} runs within the demo recorded before them + 15 ms; the most above it {name} ({excess:+.1f} ms)")
steps = load("bloom.camera-steps")
if steps and steps.get("median_change_on_screen_ms") is not None and floor is not None and chain_ms is not None:
    bound = floor + chain_ms + 15
    lines.append(f"- `bloom.ron` camera change on screen: median {steps['median_change_on_screen_ms']:.1f} ms over {len(steps['changes_on_screen_ms'])} changes, against the demo's frame {floor:.1f} + the chain's GPU time {chain_ms:.1f} + 15 = {bound:.1f} ms")
drag = load("bloom-gaussian.camera-drag")
if drag and floor is not None:
    lines.append(f"- `bloom-gaussian.ron` drag: UI frames median {drag['median_ms']:.1f} ms against the demo's {floor:.1f} + the pacing share + 15 ms (the share is 25 ms, or the UI's own part of the last frame where that is longer)")
open(report, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
echo "report: $report ($failures run(s) failed)" >&2
((failures == 0))
