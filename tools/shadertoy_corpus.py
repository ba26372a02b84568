"""The Shadertoy corpus measured: each single-pass shader of the sample in
../shared/shadertoy/json/ rendered by shaderlab (imported from the site's
JSON), by OpenGL (Mesa's llvmpipe through moderngl on EGL: a reference that
shares none of shaderlab's code path) and by pygfx's wgpu-shadertoy where it
is installed, at 320x180, iTime = 1 s, iFrame = 60, iMouse = 0 and a fixed
date; each render compared with OpenGL's by FLIP (`shaderlab diff`), and
frames per second at 1280x720. Run by tools/shadertoy-corpus.sh, which
installs what it needs; writes a Markdown report.

Usage: python3 shadertoy_corpus.py SHADERLAB SAMPLE_DIR WORK_DIR REPORT.md
"""

import json
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import moderngl
import numpy as np
from PIL import Image

SIZE = (320, 180)
FPS_SIZE = (1280, 720)
TIME, FRAME = 1.0, 60
DATE = (2025.0, 0.0, 1.0, 43200.0)
MATCH = 0.05

GL_PRELUDE = """#version 330
uniform vec3 iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform float iFrameRate;
uniform int iFrame;
uniform vec4 iMouse;
uniform vec4 iDate;
uniform float iSampleRate;
uniform vec3 iChannelResolution[4];
uniform float iChannelTime[4];
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
#define HW_PERFORMANCE 1
out vec4 reference_colour;
"""

GL_MAIN = """
void main() {
    vec4 colour = vec4(0.0);
    mainImage(colour, gl_FragCoord.xy);
    reference_colour = colour;
}
"""

VERTEX = """#version 330
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
"""


def canvas_png(raw, path):
    """Raw shader output (rows bottom-up, floats) as the site's 8-bit canvas
    holds it: clamped, rounded, top row first — what an imported Image pass
    (`srgb_colour`) writes to a PNG."""
    clamped = np.clip(raw[::-1, :, :3], 0.0, 1.0)
    Image.fromarray((clamped * 255.0 + 0.5).astype(np.uint8), "RGB").save(path)


def gl_texture(ctx, path, sampler):
    image = Image.open(path).convert("RGBA")
    if str(sampler.get("vflip", "true")) == "true":
        image = image.transpose(Image.FLIP_TOP_BOTTOM)
    texture = ctx.texture(image.size, 4, image.tobytes())
    wrap = sampler.get("wrap", "repeat") == "repeat"
    texture.repeat_x = texture.repeat_y = wrap
    if sampler.get("filter") == "mipmap":
        texture.build_mipmaps()
        texture.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
    elif sampler.get("filter") == "nearest":
        texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return texture


def render_gl(ctx, code, channels, size, out=None, frames=1):
    """OpenGL's render of `code`, or the first error line; the seconds a frame took."""
    try:
        program = ctx.program(vertex_shader=VERTEX, fragment_shader=GL_PRELUDE + code + GL_MAIN)
    except Exception as error:  # moderngl raises its own Error with the driver's log
        lines = [line for line in str(error).splitlines() if "error" in line.lower()]
        return (lines[0] if lines else str(error).splitlines()[-1])[:120], None
    values = {
        "iResolution": (float(size[0]), float(size[1]), 1.0), "iTime": TIME, "iTimeDelta": 1 / 60,
        "iFrameRate": 60.0, "iFrame": FRAME, "iMouse": (0.0, 0.0, 0.0, 0.0), "iDate": DATE, "iSampleRate": 44100.0,
    }
    for name, value in values.items():
        if name in program:
            program[name].value = value
    bound = []
    for unit, (channel, (texture, sampler)) in enumerate(channels.items()):
        tex = gl_texture(ctx, texture, sampler)
        tex.use(location=unit)
        bound.append(tex)
        if channel in program:
            program[channel].value = unit
    framebuffer = ctx.simple_framebuffer(size, components=4, dtype="f4")
    framebuffer.use()
    vao = ctx.vertex_array(program, [])
    start = time.perf_counter()
    for _ in range(frames):
        vao.render(moderngl.TRIANGLES, vertices=3)
    raw = np.frombuffer(framebuffer.read(components=4, dtype="f4"), dtype=np.float32).reshape(size[1], size[0], 4)
    seconds = (time.perf_counter() - start) / frames
    if out:
        canvas_png(raw, out)
    for tex in bound:
        tex.release()
    framebuffer.release()
    return None, seconds


def run(command, timeout=300):
    try:
        return subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None


def flip(shaderlab, a, b):
    done = run([shaderlab, "diff", str(a), str(b), "--json"])
    if done is None or not done.stdout.strip():
        return None
    return json.loads(done.stdout).get("flip")


def peer_render(code, out, size):
    """wgpu-shadertoy's render (its raw RGBA8 snapshot), or why there is none."""
    script = (
        "import sys, numpy as np\nfrom PIL import Image\nfrom wgpu_shadertoy import Shadertoy\n"
        f"shader = Shadertoy(open(sys.argv[1]).read(), resolution={size}, offscreen=True)\n"
        f"frame = np.asarray(shader.snapshot(time_float={TIME}, frame={FRAME}))\n"
        "Image.fromarray(frame[:, :, :3].astype(np.uint8)).save(sys.argv[2])\n"
    )
    source = out.with_suffix(".glsl")
    source.write_text(code)
    done = run([sys.executable, "-c", script, str(source), str(out)], timeout=120)
    if done is None:
        return "timed out"
    if done.returncode != 0:
        lines = [line for line in done.stderr.splitlines() if line.strip()]
        panicked = any("panicked" in line for line in lines)
        return ("panicked: " if panicked else "") + (lines[-1] if lines else "failed")[:120]
    # Its snapshot holds the canvas bytes as written, as the other two PNGs do.
    return None


def peer_available():
    done = run([sys.executable, "-c", "import wgpu_shadertoy"])
    return done is not None and done.returncode == 0


def main():
    shaderlab, sample, work, report = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), Path(sys.argv[4])
    work.mkdir(parents=True, exist_ok=True)
    ctx = moderngl.create_standalone_context(backend="egl", require=330)
    gl_renderer = ctx.info["GL_RENDERER"]
    peer = peer_available()
    if (sample / "textures").is_dir():
        shutil.copytree(sample / "textures", work / "textures", dirs_exist_ok=True)
    rows, totals = [], {"shaders": 0, "gl": 0, "ours": 0, "ours_match": 0, "peer": 0, "peer_match": 0, "panics": 0}
    for source in sorted((sample / "json").glob("*.json")):
        shader = json.loads(source.read_text())
        shader = shader.get("Shader", shader)
        passes = shader["renderpass"]
        if [p["type"] for p in passes] != ["image"]:
            continue  # the single-pass shaders: OpenGL's harness runs one pass
        name = source.stem
        totals["shaders"] += 1
        code = passes[0]["code"]
        channels, unusable = {}, None
        for channel in passes[0]["inputs"]:
            kind = channel.get("ctype") or channel.get("type")
            texture = work / "textures" / Path(channel.get("src") or channel.get("filepath", "")).name
            if kind != "texture" or not texture.is_file():
                unusable = f"a {kind} input the harness does not give"
            channels[f"iChannel{channel['channel']}"] = (texture, channel.get("sampler", {}))
        gl_png = work / f"{name}.opengl.png"
        gl_error, _ = (unusable, None) if unusable else render_gl(ctx, code, channels, SIZE, gl_png)
        totals["gl"] += gl_error is None
        shutil.copy(source, work / f"{name}.json")
        folder = work / name
        shutil.rmtree(folder, ignore_errors=True)
        imported = run([shaderlab, "import", str(work / f"{name}.json"), "-o", str(folder)])
        ours_png = work / f"{name}.shaderlab.png"
        clock = ["--time", str(TIME), "--frames", str(FRAME + 1), "--date", "2025-01-01T12:00:00"]
        ours_error = None
        if imported is None or imported.returncode != 0:
            ours_error = "import: " + (imported.stderr.strip().splitlines()[-1] if imported else "timed out")
        else:
            size = f"{SIZE[0]}x{SIZE[1]}"
            done = run([shaderlab, "render", str(folder / "preset.ron"), "-o", str(ours_png), "--size", size] + clock)
            if done is None or done.returncode != 0:
                lines = done.stderr.strip().splitlines() if done else ["timed out"]
                ours_error = lines[0] if lines else "failed"
                totals["panics"] += "panicked" in (done.stderr if done else "")
        ours_flip = flip(shaderlab, ours_png, gl_png) if ours_error is None and gl_error is None else None
        totals["ours"] += ours_error is None
        totals["ours_match"] += ours_flip is not None and ours_flip <= MATCH
        ours_fps = None
        if ours_error is None:
            done = run([shaderlab, "render", str(folder / "preset.ron"), "-o", str(work / f"{name}.720p.png"),
                        "--size", f"{FPS_SIZE[0]}x{FPS_SIZE[1]}", "--json"] + clock)
            if done is not None and done.returncode == 0:
                ms = sum(p.get("ms") or 0.0 for p in json.loads(done.stdout)["passes"])
                ours_fps = 1000.0 / ms if ms > 0 else None
        _, gl_seconds = render_gl(ctx, code, channels, FPS_SIZE, frames=3) if gl_error is None else (None, None)
        peer_error, peer_flip = "not installed", None
        if peer:
            peer_png = work / f"{name}.wgpu-shadertoy.png"
            peer_error = peer_render(code, peer_png, SIZE)
            if peer_error is None and gl_error is None:
                peer_flip = flip(shaderlab, peer_png, gl_png)
            totals["peer"] += peer_error is None
            totals["peer_match"] += peer_flip is not None and peer_flip <= MATCH
        rows.append((name, gl_error, gl_seconds, ours_error, ours_flip, ours_fps, peer_error, peer_flip))
        print(name, "gl:", gl_error or "ok", "| shaderlab:", ours_error or f"FLIP {ours_flip}", "| peer:",
              peer_error or f"FLIP {peer_flip}", flush=True)
    write_report(report, gl_renderer, peer, totals, rows)


def short(error):
    """An error as a table cell: its place and message, without the paths."""
    error = re.sub(r"^.*?\.glsl:(\d+):\d+: ", r"line \1: ", error)
    error = re.sub(r"^\s*Error \{ kind: (\w+)\(?(.*?)\)?, meta: .*$", r"\1 \2", error)
    error = error.replace("error: ", "").replace("|", "/").strip()
    return error if len(error) <= 90 else error[:87] + "…"


def cell(error, value, fmt):
    if error:
        return short(error)
    return fmt.format(value) if value is not None else "–"


def write_report(report, gl_renderer, peer, totals, rows):
    lines = [
        "# The Shadertoy corpus against OpenGL",
        "",
        f"`tools/shadertoy-corpus.sh`: the single-pass shaders of `../shared/shadertoy/json/` at {SIZE[0]}x{SIZE[1]},"
        f" iTime = {TIME} s, iFrame = {FRAME}, iMouse = 0; reference: OpenGL on `{gl_renderer}` (moderngl, EGL);"
        f" matched: FLIP <= {MATCH} against it; frames per second at {FPS_SIZE[0]}x{FPS_SIZE[1]} (shaderlab: GPU"
        " time of its passes; OpenGL: wall time of a draw and read-back).",
        "",
        "| | shaders | rendered | matched OpenGL | panics |",
        "|---|---|---|---|---|",
        f"| OpenGL | {totals['shaders']} | {totals['gl']} | (the reference) | – |",
        f"| shaderlab | {totals['shaders']} | {totals['ours']} | {totals['ours_match']} | {totals['panics']} |",
        f"| wgpu-shadertoy | {totals['shaders']} | {totals['peer'] if peer else 'not installed'} |"
        f" {totals['peer_match'] if peer else '–'} | – |",
        "",
        "| shader | OpenGL | OpenGL fps | shaderlab FLIP | shaderlab fps | wgpu-shadertoy FLIP |",
        "|---|---|---|---|---|---|",
    ]
    for name, gl_error, gl_seconds, ours_error, ours_flip, ours_fps, peer_error, peer_flip in rows:
        gl_fps = 1.0 / gl_seconds if gl_seconds else None
        lines.append(
            f"| {name} | {cell(gl_error, 'ok', '{}')} | {cell(None, gl_fps, '{:.1f}')} |"
            f" {cell(ours_error, ours_flip, '{:.3f}')} | {cell(None, ours_fps, '{:.1f}')} |"
            f" {cell(peer_error, peer_flip, '{:.3f}')} |"
        )
    Path(report).write_text("\n".join(lines) + "\n")
    print(f"wrote {report}")


if __name__ == "__main__":
    main()
