#!/usr/bin/env bash
# shaderlab's passes run by a host that is not shaderlab (#40): each preset
# exported with `--as wgsl`, its passes drawn by tools/wgpu-host from
# params.json and the WGSL files alone, and every pass compared with what
# shaderlab rendered into the export (`passes/NAME.exr`) by `shaderlab diff`.
# The bundled bloom-seed, phong and toon presets, and two multipass Shadertoy
# imports from ../shared/shadertoy where it is present. Not part of CI.
#
#   tools/wgpu-host.sh [SIZE]        (default 320x180)
set -euo pipefail
size=${1:-320x180}
cd "$(dirname "$0")/.."
cargo build --release --locked -p shaderlab -p wgpu-host >&2
shaderlab=target/release/shaderlab
host=target/release/wgpu-host
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

presets=(presets/bloom-seed.ron presets/phong.ron presets/toon.ron presets/bloom.ron)
for set in three_pass_dof goo; do
    json=../shared/shadertoy/json/$set.json
    if [ -f "$json" ]; then
        "$shaderlab" import "$json" -o "$work/$set" > /dev/null
        presets+=("$work/$set/preset.ron")
    else
        echo "skipped: $set: $json is not beside this checkout"
    fi
done

printf '%-28s %-24s %s\n' preset pass "max abs (host against shaderlab)"
for preset in "${presets[@]}"; do
    name=$(basename "$(dirname "$preset")")
    [ "$name" = presets ] && name=$(basename "$preset" .ron)
    "$shaderlab" export "$preset" --dir "$work/$name-export" --size "$size" --as wgsl
    "$host" "$work/$name-export" "$work/$name-host" > /dev/null
    for drawn in "$work/$name-host"/*.exr; do
        pass=$(basename "$drawn" .exr)
        max_abs=$("$shaderlab" diff "$work/$name-export/passes/$pass.exr" "$drawn" --json | python3 -c 'import json, sys; print(json.load(sys.stdin)["max_abs"])')
        printf '%-28s %-24s %s\n' "$name" "$pass" "$max_abs"
    done
done
