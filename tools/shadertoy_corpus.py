"""The Shadertoy corpus measured: every shader of the sample in
../shared/shadertoy/json/ and of more/json/, single-pass and multipass,
rendered by shaderlab (imported from the site's JSON), by OpenGL (Mesa's
llvmpipe through moderngl on EGL: a reference that shares none of
shaderlab's code path; multipass sets frame by frame as the site runs them)
and, for single passes, by pygfx's wgpu-shadertoy where it is installed, at
320x180, frames 0..60 ending at iTime = 1 s, iMouse = 0 and a fixed date;
each render compared with OpenGL's by FLIP (`shaderlab diff`), and frames
per second of single passes at 1280x720. Run by tools/shadertoy-corpus.sh, which
installs what it needs; writes a Markdown report.

Usage: python3 shadertoy_corpus.py SHADERLAB SAMPLE_DIR WORK_DIR REPORT.md [sample] [more]
(both sets unless named; SHADERTOY_ONLY=name,name measures only those shaders).
"""

import json
import os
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
    """OpenGL's render of `code`, or the first error line; the seconds a frame
    took in the steady state: one untimed draw first (llvmpipe compiles a
    program's pipeline at its first draw, 30-50 ms for a Shadertoy pass), then
    the median of `frames` draws, each waited for."""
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
    vao.render(moderngl.TRIANGLES, vertices=3)
    ctx.finish()
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        vao.render(moderngl.TRIANGLES, vertices=3)
        ctx.finish()
        times.append(time.perf_counter() - start)
    raw = np.frombuffer(framebuffer.read(components=4, dtype="f4"), dtype=np.float32).reshape(size[1], size[0], 4)
    seconds = sorted(times)[len(times) // 2]
    if out:
        canvas_png(raw, out)
    for tex in bound:
        tex.release()
    framebuffer.release()
    return None, seconds


GLSL_VALUE_TYPES = re.compile(r"(?:[biud]?vec[234]|mat[234](?:x[234])?|float|int|uint|bool)")
DEFINITION = re.compile(r"\b(\w+)\s+(\w+)\s*\(([^(){};]*)\)\s*\{")


UNINITIALISED = re.compile(r"(?:^|(?<=[;{}]))([ \t]*)((?:highp |mediump |lowp )?)(" + GLSL_VALUE_TYPES.pattern
                           + r")\s+(\w+(?:\s*,\s*\w+)*)\s*;", re.M)


def as_the_site_calls(code):
    """`code` with every variable and `out` parameter of a built-in type
    that is declared without a value given zero: the site's WebGL (ANGLE)
    zero-initialises every variable, so a shader that reads one before
    writing it (`fragColor = mix(fragColor, …)`, a function filling only some
    of its `out vec4`, a `vec4 pick;` written on some paths) reads 0 there;
    Mesa leaves them undefined, which is not the site's picture. Variables and
    parameters of a struct or array type are left as they are; lines stay."""
    structs = [m.span() for m in re.finditer(r"\bstruct\s*\w*\s*\{[^}]*\}", code)]

    def declared(match):
        if any(start < match.start() < end for start, end in structs):
            return match.group(0)  # a member, not a variable
        kind = match.group(3)
        names = [name.strip() for name in match.group(4).split(",")]
        if kind in ("return", "else") or any(name in ("return", "else") for name in names):
            return match.group(0)
        given = ", ".join(f"{name} = {kind}(0)" for name in names)
        return f"{match.group(1)}{match.group(2)}{kind} {given};"
    code = UNINITIALISED.sub(declared, code)

    def zeroed(match):
        zeros = []
        for parameter in match.group(3).split(","):
            words = parameter.replace("highp", "").replace("mediump", "").replace("lowp", "").split()
            if len(words) == 3 and words[0] == "out" and GLSL_VALUE_TYPES.fullmatch(words[1]) and "[" not in words[2]:
                zeros.append(f" {words[2]} = {words[1]}(0);")
        return match.group(0) + "".join(zeros)
    return DEFINITION.sub(zeroed, code)


def gl_prelude(kinds):
    """The site's uniforms, each channel declared as the type its input is."""
    declared = {"cubemap": "samplerCube", "volume": "sampler3D"}
    prelude = GL_PRELUDE
    for k in range(4):
        prelude = prelude.replace(f"uniform sampler2D iChannel{k};", f"uniform {declared.get(kinds.get(k), 'sampler2D')} iChannel{k};")
    return prelude


def black(ctx, kind):
    """What the site's channel reads before its data loads: (0, 0, 0, 0)."""
    if kind == "cubemap":
        return ctx.texture_cube((1, 1), 4, bytes(4 * 6))
    if kind == "volume":
        return ctx.texture3d((1, 1, 1), 4, bytes(4))
    return ctx.texture((1, 1), 4, bytes(4))


def render_gl_passes(ctx, passes, common, work, size, out, buffers_out=None):
    """OpenGL's render of a set of the site's passes, Buffers A-D then the
    Image pass, frames 0..FRAME at iTime = frame / 60 as the site runs
    them, each buffer an RGBA32F texture read as this frame left it when its
    writer ran earlier, else as the last frame did; a channel with nothing
    to read (unbound, a missing file, a stream) reads black. With
    `buffers_out` (a dict), each pass's last frame as raw floats, rows top
    first, by pass name (to compare one buffer with shaderlab's). The first
    error line, or None."""
    buffers = sorted((p for p in passes if p["type"] == "buffer"), key=lambda p: p["name"])
    image = [p for p in passes if p["type"] == "image"][:1]
    order = buffers + image
    writers = {}
    for at, p in enumerate(order):
        for output in p.get("outputs", [])[:1]:
            writers[str(output["id"])] = at
    programs, channels = [], []
    for p in order:
        kinds = {int(i["channel"]): (i.get("ctype") or i.get("type")) for i in p.get("inputs", [])}
        code = as_the_site_calls((common + "\n" if common else "") + p["code"])
        try:
            programs.append(ctx.program(vertex_shader=VERTEX, fragment_shader=gl_prelude(kinds) + code + GL_MAIN))
        except Exception as error:
            lines = [line for line in str(error).splitlines() if "error" in line.lower()]
            return (lines[0] if lines else str(error).splitlines()[-1])[:120]
        channels.append(p.get("inputs", []))
    targets = [[ctx.texture(size, 4, dtype="f4") for _ in range(2)] for _ in order]
    for pair in targets:
        for tex in pair:
            tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
            tex.repeat_x = tex.repeat_y = False
            ctx.framebuffer(color_attachments=[tex]).clear(0.0, 0.0, 0.0, 0.0)
    files = {}
    blacks = {}
    raw = None
    # A single pass reads no frame before its own: only the last is drawn.
    for frame in range(FRAME + 1) if buffers else [FRAME]:
        now = frame % 2
        for at, (program, inputs) in enumerate(zip(programs, channels)):
            values = {
                # The site's first frame follows its reset at once: its iTimeDelta is (nearly) 0.
                "iResolution": (float(size[0]), float(size[1]), 1.0), "iTime": frame / 60.0,
                "iTimeDelta": 1 / 60 if frame else 0.0,
                "iFrameRate": 60.0, "iFrame": frame, "iMouse": (0.0, 0.0, 0.0, 0.0), "iDate": DATE,
                "iSampleRate": 44100.0,
            }
            for name, value in values.items():
                if name in program:
                    program[name].value = value
            resolutions = [(0.0, 0.0, 0.0)] * 4
            for unit, channel in enumerate(inputs):
                k, kind = int(channel["channel"]), channel.get("ctype") or channel.get("type")
                sampler = channel.get("sampler", {})
                tex = None
                if kind == "buffer" and str(channel.get("id")) in writers:
                    writer = writers[str(channel["id"])]
                    tex = targets[writer][now if writer < at else 1 - now]
                    nearest = sampler.get("filter") == "nearest"
                    tex.filter = (moderngl.NEAREST, moderngl.NEAREST) if nearest else (moderngl.LINEAR, moderngl.LINEAR)
                    tex.repeat_x = tex.repeat_y = sampler.get("wrap") == "repeat"
                elif kind == "texture":
                    path = work / "textures" / Path(channel.get("src") or channel.get("filepath", "")).name
                    if path.is_file():
                        key = (path, json.dumps(sampler, sort_keys=True))
                        if key not in files:
                            files[key] = gl_texture(ctx, path, sampler)
                        tex = files[key]
                if tex is None:
                    tex = blacks.setdefault(kind, black(ctx, kind))
                tex.use(location=unit)
                if f"iChannel{k}" in program:
                    program[f"iChannel{k}"].value = unit
                resolutions[k] = (float(tex.width), float(tex.height), 1.0) if hasattr(tex, "width") else (1.0, 1.0, 1.0)
            # A channel the code reads and the JSON binds nothing to reads black, as on the site (not
            # whatever texture is left on unit 0).
            bound_channels = {int(channel["channel"]) for channel in inputs}
            for k in range(4):
                if k not in bound_channels and f"iChannel{k}" in program:
                    unit = len(inputs) + k
                    blacks.setdefault("texture", black(ctx, "texture")).use(location=unit)
                    program[f"iChannel{k}"].value = unit
            if "iChannelResolution" in program:
                uniform = program["iChannelResolution"]
                uniform.value = resolutions[: uniform.array_length] if uniform.array_length > 1 else resolutions[0]
            framebuffer = ctx.framebuffer(color_attachments=[targets[at][now]])
            framebuffer.use()
            ctx.vertex_array(program, []).render(moderngl.TRIANGLES, vertices=3)
            if frame == FRAME and (at == len(order) - 1 or buffers_out is not None):
                raw = np.frombuffer(targets[at][now].read(), dtype=np.float32).reshape(size[1], size[0], 4)
                if buffers_out is not None:
                    buffers_out[order[at]["name"]] = raw[::-1].copy()
    canvas_png(raw, out)
    return None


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


def peer_fps(code, work, name):
    """wgpu-shadertoy's frames per second at FPS_SIZE: the wall time of its
    second snapshot (the first compiles the pipeline), readback included —
    it has no other way to wait for a frame; None where it fails."""
    script = (
        "import sys, time\nfrom wgpu_shadertoy import Shadertoy\n"
        f"shader = Shadertoy(open(sys.argv[1]).read(), resolution={FPS_SIZE}, offscreen=True)\n"
        f"shader.snapshot(time_float={TIME}, frame={FRAME})\n"
        "start = time.perf_counter()\n"
        f"shader.snapshot(time_float={TIME}, frame={FRAME})\n"
        "print(time.perf_counter() - start)\n"
    )
    source = work / f"{name}.peer-fps.glsl"
    source.write_text(code)
    done = run([sys.executable, "-c", script, str(source)], timeout=300)
    if done is None or done.returncode != 0:
        return None
    seconds = float(done.stdout.split()[-1])
    return 1.0 / seconds if seconds > 0 else None


def peer_available():
    done = run([sys.executable, "-c", "import wgpu_shadertoy"])
    return done is not None and done.returncode == 0


def measure_set(shaderlab, ctx, peer, json_dir, work, totals, rows, progress):
    """Every shader of `json_dir` through OpenGL, shaderlab and (single-pass)
    wgpu-shadertoy; `progress()` after each, so a run cut short leaves its report."""
    if (json_dir.parent / "textures").is_dir():
        shutil.copytree(json_dir.parent / "textures", work / "textures", dirs_exist_ok=True)
    only = set(filter(None, os.environ.get("SHADERTOY_ONLY", "").split(",")))
    for source in sorted(json_dir.glob("*.json")):
        if only and source.stem not in only:
            continue
        shader = json.loads(source.read_text())
        shader = shader.get("Shader", shader)
        passes = shader["renderpass"]
        single = [p["type"] for p in passes] == ["image"]
        name = source.stem
        totals["shaders"] += 1
        totals["multipass"] += not single
        common = next((p["code"] for p in passes if p["type"] == "common"), None)
        gl_png = work / f"{name}.opengl.png"
        try:
            gl_error = render_gl_passes(ctx, passes, common, work, SIZE, gl_png)
        except Exception as error:  # the harness's own limits (a uniform it cannot set) are the reference's failure
            gl_error = f"harness: {error}"[:120]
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
            totals["imported"] += 1
            totals["warned"] += "warning:" in imported.stderr
            size = f"{SIZE[0]}x{SIZE[1]}"
            done = run([shaderlab, "render", str(folder / "preset.ron"), "-o", str(ours_png), "--size", size] + clock,
                       timeout=900)
            if done is None or done.returncode != 0:
                lines = done.stderr.strip().splitlines() if done else ["timed out"]
                ours_error = lines[0] if lines else "failed"
                totals["panics"] += "panicked" in (done.stderr if done else "") or (done is not None and done.returncode < 0)
        ours_flip = flip(shaderlab, ours_png, gl_png) if ours_error is None and gl_error is None else None
        totals["ours"] += ours_error is None
        totals["ours_both"] += ours_error is None and gl_error is None
        totals["ours_match"] += ours_flip is not None and ours_flip <= MATCH
        ours_fps, gl_seconds = None, None
        if single and ours_error is None:
            # After a round untimed, as OpenGL's: the driver's first draw of a pipeline compiles it.
            # The median of three renders, as OpenGL's of three draws: one render alone is at this
            # machine's mercy (a frame of one run took 1.5x another's).
            times = []
            for _ in range(3):
                done = run([shaderlab, "render", str(folder / "preset.ron"), "-o", str(work / f"{name}.720p.png"),
                            "--size", f"{FPS_SIZE[0]}x{FPS_SIZE[1]}", "--json", "--warm", "1"] + clock)
                if done is None or done.returncode != 0:
                    break
                times.append(sum(p.get("ms") or 0.0 for p in json.loads(done.stdout)["passes"]))
            ms = sorted(times)[len(times) // 2] if len(times) == 3 else 0.0
            ours_fps = 1000.0 / ms if ms > 0 else None
        if single and gl_error is None:
            inputs = {f"iChannel{c['channel']}": (work / "textures" / Path(c.get("src") or c.get("filepath", "")).name,
                                                  c.get("sampler", {})) for c in passes[0]["inputs"]
                      if (c.get("ctype") or c.get("type")) == "texture"}
            if all(texture.is_file() for texture, _ in inputs.values()):
                _, gl_seconds = render_gl(ctx, passes[0]["code"], inputs, FPS_SIZE, frames=3)
        peer_error, peer_flip, peer_speed = ("not installed" if not peer else "multipass: not run"), None, None
        if peer and single:
            peer_png = work / f"{name}.wgpu-shadertoy.png"
            peer_error = peer_render(passes[0]["code"], peer_png, SIZE)
            if peer_error is None and gl_error is None:
                peer_flip = flip(shaderlab, peer_png, gl_png)
            if peer_error is None:
                peer_speed = peer_fps(passes[0]["code"], work, name)
            totals["peer"] += peer_error is None
            totals["peer_match"] += peer_flip is not None and peer_flip <= MATCH
        # wgpu-shadertoy leaves HW_PERFORMANCE undefined: a shader testing it renders less there.
        kind = "multipass" if not single else ("single†" if "HW_PERFORMANCE" in passes[0]["code"] else "single")
        rows.append((name, kind, gl_error, gl_seconds, ours_error, ours_flip, ours_fps, peer_error, peer_flip,
                     peer_speed))
        print(name, "gl:", gl_error or "ok", "| shaderlab:", ours_error or f"FLIP {ours_flip}", "| peer:",
              peer_error or f"FLIP {peer_flip}", flush=True)
        progress()


def main():
    shaderlab, sample, work, report = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), Path(sys.argv[4])
    work.mkdir(parents=True, exist_ok=True)
    ctx = moderngl.create_standalone_context(backend="egl", require=330)
    gl_renderer = ctx.info["GL_RENDERER"]
    peer = peer_available()
    sets = []
    chosen = sys.argv[5:] or ["sample", "more"]
    for label, json_dir in [("the sample", sample / "json"), ("more/", sample / "more" / "json")]:
        if not json_dir.is_dir() or label.strip("/").split()[-1] not in chosen:
            continue
        totals = {key: 0 for key in ["shaders", "multipass", "gl", "imported", "warned", "ours", "ours_both",
                                      "ours_match", "peer", "peer_match", "panics"]}
        rows = []
        set_work = work / label.strip("/").replace(" ", "_")
        set_work.mkdir(parents=True, exist_ok=True)
        sets.append((label, totals, rows))
        measure_set(shaderlab, ctx, peer, json_dir, set_work, totals, rows,
                    lambda: write_report(report, gl_renderer, peer, sets))
    write_report(report, gl_renderer, peer, sets)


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


def write_report(report, gl_renderer, peer, sets):
    lines = [
        "# The Shadertoy corpus against OpenGL",
        "",
        f"`tools/shadertoy-corpus.sh`: every shader of `../shared/shadertoy/json/` and `more/json/` at {SIZE[0]}x{SIZE[1]},"
        f" frames 0 to {FRAME} at iTime = frame / 60 (the last at {TIME} s), iMouse = 0, as the site runs them;"
        f" reference: OpenGL on `{gl_renderer}` (moderngl, EGL), multipass sets frame by frame with RGBA32F buffers,"
        " a channel with nothing to read black as on the site; matched: FLIP <= "
        f"{MATCH} against it; frames per second of single-pass shaders at {FPS_SIZE[0]}x{FPS_SIZE[1]} in the steady"
        " state, each after a frame untimed that compiles its pipeline (shaderlab: GPU time of its passes, `render"
        " --warm 1`, the median of 3 renders; OpenGL: wall time of a draw waited for, the median of 3;"
        " wgpu-shadertoy: wall time of its second snapshot, readback included). wgpu-shadertoy runs single passes"
        " only, and leaves `HW_PERFORMANCE` undefined:"
        " a shader marked † tests it and renders less there than in the other two.",
        "",
        "| set | shaders (multipass) | OpenGL renders | imported (with a warning) | shaderlab renders |"
        " of OpenGL's, matched | panics | wgpu-shadertoy renders / matched |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for label, t, _ in sets:
        peer_cell = f"{t['peer']} / {t['peer_match']}" if peer else "not installed"
        lines.append(
            f"| {label} | {t['shaders']} ({t['multipass']}) | {t['gl']} | {t['imported']} ({t['warned']}) |"
            f" {t['ours']} | {t['ours_match']} of {t['ours_both']} | {t['panics']} | {peer_cell} |"
        )
    for label, _, rows in sets:
        lines += [
            "",
            f"## {label}",
            "",
            "| shader | passes | OpenGL | OpenGL fps | shaderlab FLIP | shaderlab fps | wgpu-shadertoy FLIP"
            " | wgpu-shadertoy fps |",
            "|---|---|---|---|---|---|---|---|",
        ]
        for name, kind, gl_error, gl_seconds, ours_error, ours_flip, ours_fps, peer_error, peer_flip, peer_speed in rows:
            gl_fps = 1.0 / gl_seconds if gl_seconds else None
            lines.append(
                f"| {name} | {kind} | {cell(gl_error, 'ok', '{}')} | {cell(None, gl_fps, '{:.3g}')} |"
                f" {cell(ours_error, ours_flip, '{:.3f}')} | {cell(None, ours_fps, '{:.3g}')} |"
                f" {cell(peer_error, peer_flip, '{:.3f}')} | {cell(None, peer_speed, '{:.3g}')} |"
            )
    Path(report).write_text("\n".join(lines) + "\n")
    print(f"wrote {report}")


if __name__ == "__main__":
    main()
