"""A light pass's cost at 1280x720, first frame and steady state, in
shaderlab (Vulkan, GPU time of `render --json`, with `--warm 0` and `--warm
1`) and in OpenGL on the same Mesa (moderngl on EGL, each draw waited for):
a bare pass, and the trivial Shadertoy shader stored as the site's canvas
(`srgb_colour`, as `import` makes the Image pass: rgba8unorm-srgb) and as
linear rgba32float; in OpenGL the same shader with and without an sRGB
decode in the shader (#42; figures/pass-cost.md). Run by tools/pass-cost.sh.

    python tools/pass-cost.py SHADERLAB WORK [ROUNDS]
"""

import json
import subprocess
import sys
import time
from pathlib import Path

import moderngl

SIZE = (1280, 720)
TRIVIAL = "void mainImage(out vec4 c, in vec2 fragCoord) { c = vec4(fragCoord / iResolution.xy, 0, 1); }\n"
VERTEX = "#version 330\nvoid main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2); gl_Position = vec4(p * 2.0 - 1.0, 0, 1); }"
DECODE = " c.rgb = pow((c.rgb + 0.055) / 1.055, vec3(2.4));"


def shaderlab_presets(work):
    """The presets measured: name → preset path."""
    (work / "uv.wgsl").write_text(
        "@fragment\nfn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {\n"
        "    return vec4<f32>(uv, 0.0, 1.0);\n}\n")
    presets = {}
    for fmt in ["Rgba8Unorm", "Rgba32Float"]:
        path = work / f"uv_{fmt}.ron"
        path.write_text(f'Preset(version: 1, name: "uv", size: (1280, 720), passes: [(name: "uv", filter: "uv.wgsl", '
                        f'format: {fmt})], output: "uv")\n')
        presets[f"bare pass, {fmt.lower()}"] = path
    (work / "trivial.glsl").write_text(TRIVIAL)
    for srgb in ["true", "false"]:
        path = work / f"trivial_{srgb}.ron"
        path.write_text(f'Preset(version: 1, name: "t", size: (1280, 720), passes: [(name: "image", shadertoy: '
                        f'"trivial.glsl", srgb_colour: {srgb})], output: "image")\n')
        presets["trivial Shadertoy pass, " + ("the site's canvas (srgb_colour)" if srgb == "true"
                                              else "rgba32float")] = path
    return presets


def shaderlab_ms(shaderlab, preset, warm, out):
    done = subprocess.run([shaderlab, "render", str(preset), "--size", f"{SIZE[0]}x{SIZE[1]}", "--warm", str(warm),
                           "--json", "-o", str(out)], capture_output=True, text=True, check=True)
    return sum(p.get("ms") or 0.0 for p in json.loads(done.stdout)["passes"])


def opengl_ms(ctx, decode, dtype, draws=12):
    """The first draw's ms and the median of the later ones."""
    body = "c = vec4(gl_FragCoord.xy / iResolution.xy, 0, 1);" + (DECODE if decode else "")
    program = ctx.program(vertex_shader=VERTEX,
                          fragment_shader="#version 330\nuniform vec3 iResolution; out vec4 c; void main() { " + body + " }")
    program["iResolution"].value = (float(SIZE[0]), float(SIZE[1]), 1.0)
    framebuffer = ctx.simple_framebuffer(SIZE, components=4, dtype=dtype)
    framebuffer.use()
    vao = ctx.vertex_array(program, [])
    times = []
    for _ in range(draws):
        ctx.finish()
        start = time.perf_counter()
        vao.render(moderngl.TRIANGLES, vertices=3)
        ctx.finish()
        times.append((time.perf_counter() - start) * 1000)
    framebuffer.release()
    return times[0], sorted(times[1:])[len(times[1:]) // 2]


def main():
    shaderlab, work = sys.argv[1], Path(sys.argv[2])
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    work.mkdir(parents=True, exist_ok=True)
    print("| pass at 1280x720 | first frame (ms) | steady state (ms) |")
    print("|---|---|---|")
    for name, preset in shaderlab_presets(work).items():
        out = work / "out.exr"
        first = sorted(shaderlab_ms(shaderlab, preset, 0, out) for _ in range(rounds))
        steady = sorted(shaderlab_ms(shaderlab, preset, 1, out) for _ in range(rounds))
        print(f"| shaderlab, {name} | {first[len(first) // 2]:.2f} | {steady[len(steady) // 2]:.2f} |", flush=True)
    ctx = moderngl.create_standalone_context(backend="egl")
    for dtype, label in [("f1", "RGBA8"), ("f4", "RGBA32F")]:
        for decode in [False, True]:
            runs = sorted(opengl_ms(ctx, decode, dtype) for _ in range(rounds))
            first, steady = runs[len(runs) // 2]
            what = "the trivial shader" + (", sRGB decoded" if decode else "")
            print(f"| OpenGL ({ctx.info['GL_RENDERER']}), {what}, {label} | {first:.2f} | {steady:.2f} |", flush=True)


if __name__ == "__main__":
    main()
