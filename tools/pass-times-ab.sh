#!/usr/bin/env bash
# Each pass's GPU time (timestamp queries, `render --json`) for two shaderlab
# binaries, alternated in one run so that both see the same machine: a bare
# WGSL pass and a trivial Shadertoy pass at 1280×720 (the fixed cost of a
# fragment, #42), and the bloom preset at 1920×1080. Prints each pass's
# median over the rounds, then the ratio old / new.
#
#   tools/pass-times-ab.sh OLD_BINARY NEW_BINARY [ROUNDS]
set -euo pipefail
old=$1
new=$2
rounds=${3:-3}
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cat > "$work/uv.wgsl" <<'WGSL'
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(uv, 0.0, 1.0);
}
WGSL
cat > "$work/uv.ron" <<'RON'
Preset(version: 1, name: "uv", size: (1280, 720), passes: [(name: "uv", filter: "uv.wgsl", format: Rgba32Float)], output: "uv")
RON
cat > "$work/trivial.glsl" <<'GLSL'
void mainImage(out vec4 c, in vec2 fragCoord) { c = vec4(fragCoord / iResolution.xy, 0, 1); }
GLSL
"$new" import "$work/trivial.glsl" -o "$work/trivial" > /dev/null

cases=("uv|$work/uv.ron|" "shadertoy|$work/trivial/preset.ron|--size 1280x720" "bloom|presets/bloom.ron|--size 1920x1080")
for round in $(seq "$rounds"); do
    for which in old new; do
        binary=${!which}
        for case in "${cases[@]}"; do
            IFS='|' read -r name preset size <<< "$case"
            # shellcheck disable=SC2086
            "$binary" render "$preset" $size --frames 3 --json -o "$work/out.exr" 2> /dev/null \
                | python3 -c "
import json, sys
for p in json.load(sys.stdin)['passes']:
    if p.get('ms') is not None:
        print('$which', '$name/' + p['name'], p['ms'])"
        done
    done
done | python3 -c "
import sys, statistics, collections
times = collections.defaultdict(list)
for line in sys.stdin:
    which, name, ms = line.split()
    times[(name, which)].append(float(ms))
names = sorted({name for name, _ in times}, key=lambda n: list(dict.fromkeys(k[0] for k in times)).index(n))
print(f'{\"pass\":32} {\"old ms\":>8} {\"new ms\":>8} {\"old/new\":>8}')
for name in names:
    old, new = statistics.median(times[(name, 'old')]), statistics.median(times[(name, 'new')])
    print(f'{name:32} {old:8.2f} {new:8.2f} {old / new:8.2f}')
"
