//! The GLSL ES that naga's GLSL frontend refuses or reads wrongly, and that
//! shaderlab rewrites before it parses a Shadertoy pass
//! (`src/shader/glsl/naga_rewrites.rs`, `sampler_params.rs`, `call_order.rs`),
//! all in one shader of ours: it compiles, means what GLSL says (each
//! construct's value is checked on the GPU's picture) and equals the
//! debugger's exact evaluation, which runs the rewritten IR.

use crate::common;

/// Each construct of the list once; every term of the colour is 1 or
/// the height from the bottom where the rewrites keep GLSL's meaning.
const REWRITTEN: &str = "// A prototype whose body, below, calls a function defined after it.
float weight(float x);
float ramp(float x) { return x; }
float weight(float x) { return ramp(x) * 0.5; }
vec3 picked[2], other;
const float[] scales = float[3](0.25, 0.5, 1.0);
float offsets[] = float[](0.0, 0.125);
vec4 sampled(sampler2D tex, const in vec2 uv) { return texture(tex, uv); }
vec4 twice(in sampler2D tex, vec2 uv) { return sampled(tex, uv) * 2.0; }
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    other = vec3(1.0);
    picked[1] = vec3(0.5);
    mat2 turn = mat2(vec4(1.0, 0.0, 0.0, 1.0));
    vec2 uv = fragCoord / iResolution.xy;
    uv.xy *= turn;
    float up = gl_FragCoord.y / iResolution.y;
    float one = other.y * scales[2] + offsets[1] * 8.0 - picked[1].x * 2.0 + dot(0.5, 0.0);
    fragColor = vec4(twice(iChannel0, uv).g * weight(1.0), up, one, 1.0);
}
";

const GRADIENT: &str = r#"void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(0.0, fragCoord.y / iResolution.y, 0.0, 1.0);
}
"#;

/// `code` as the Image pass of a 16×32 preset whose channel 0 is `GRADIENT`,
/// rendered: the folder (kept while the preset is read), the preset and the
/// Image pass's picture.
fn rendered_on_a_gradient(code: &str) -> (tempfile::TempDir, std::path::PathBuf, shaderlab::gpu::TextureData) {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("rewritten.glsl"), code).expect("writes");
    std::fs::write(dir.path().join("gradient.glsl"), GRADIENT).expect("writes");
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "r", size: (16, 32), passes: [
            (name: "gradient", shadertoy: "gradient.glsl"),
            (name: "image", shadertoy: "rewritten.glsl", inputs: ["gradient"])], output: "image")"#,
    )
    .expect("writes");
    let out = dir.path().join("out.exr");
    let output = common::binary().arg("render").arg(&preset).arg("-o").arg(&out).output().expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let image = shaderlab::image_file::read_image(&out).expect("reads");
    (dir, preset, image)
}

#[test]
fn what_naga_refuses_in_glsl_es_runs_as_glsl_means_it() {
    let (_folder, preset, image) = rendered_on_a_gradient(REWRITTEN);
    for row in 0..32 {
        let height = (31 - row) as f32 / 32.0 + 0.5 / 32.0;
        let [read, up, one, _] = image.texel(8, row);
        assert!((read - height).abs() < 1e-5, "the channel through two sampler2D parameters, row {row}: {read}");
        assert!((up - height).abs() < 1e-5, "gl_FragCoord is y-up as on the site, row {row}: {up}");
        assert!(
            (one - 1.0).abs() < 1e-6,
            "the arrays, the mat2 of a vec4 and dot of floats mean what GLSL says, row {row}: {one}"
        );
    }
    let figures = common::reference_report(&preset, "image", &[]);
    assert!(figures["max_abs"].as_f64().is_some_and(|e| e < 1e-5), "the rewritten IR against f64: {figures}");
}

/// The constructs real shaders of `more/` brought, each a term that is 1
/// (or the channel's height, red and green; `gl_FragCoord`'s, alpha) where
/// the rewrite keeps GLSL's meaning: a channel passed by an alias macro to
/// a function that reads it in a `#define` of its body; a read and
/// `gl_FragCoord` in a macro's body; an anonymous struct; a struct array
/// and two arrays of one unsized type, sized from their initialisers; a
/// variable named `buffer`; `normalize` of a float; a path that falls off a
/// function's end (zero); a swizzle compounded into an array's element and
/// into a matrix's column, and stored into one; code after a `return` (an
/// `inout` swizzle among it), but not a `return` the preprocessor drops.
const REWRITTEN_TOO: &str = "#define ROCKS iChannel0
#define tex(a, b) textureLod(a, b, 0.)
#define FC gl_FragCoord
struct { float k; } anonymous;
struct Pair { float a; float b; };
const Pair pairs[] = Pair[](Pair(0.25, 0.75), Pair(0.5, 0.5));
float[] firsts = float[](1.0, 2.0), seconds = float[](3.0, 4.0, 5.0);
float buffer = 0.5;
float height(sampler2D t, vec2 uv) {
    #define AT(q) texture(t, q).g
    return AT(uv);
}
float sign_of(float x) {
    if (x > 0.0) { return 1.0; } else if (x < 0.0) { return -1.0; }
}
void grow(inout vec2 v) { v *= 2.0; }
vec3 after_return(vec3 p) {
    return p;
    grow(p.xy);
    p.x += 1.0;
}
float chosen_by_the_preprocessor(float x) {
#if 0
    return 0.0;
#else
    float y = x * 2.0;
    return y;
#endif
}
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    anonymous.k = 0.25;
    vec2 uv = fragCoord / iResolution.xy;
    vec3 columns[2];
    columns[0] = vec3(0.5);
    columns[1] = vec3(0.25);
    columns[1].xy *= 4.0;
    mat3 turn = mat3(1.0);
    turn[0].xy *= 2.0;
    turn[1].yz = vec2(0.5);
    float one = anonymous.k * 4.0 * (pairs[1].a + pairs[0].b - 0.25) * (seconds[2] - 4.0) * (firsts[1] - 1.0)
        * buffer * 2.0 * normalize(0.3) * sign_of(0.5) * (1.0 - sign_of(0.0)) * columns[1].x
        * after_return(vec3(1.0)).x * turn[0].x * 0.5 * turn[1].y * 2.0 * chosen_by_the_preprocessor(0.5);
    fragColor = vec4(height(ROCKS, uv), tex(iChannel0, uv).g, one, FC.y / iResolution.y);
}
";

#[test]
fn what_more_of_the_sites_shaders_need_runs_as_glsl_means_it() {
    let (_folder, preset, image) = rendered_on_a_gradient(REWRITTEN_TOO);
    for row in 0..32 {
        let height = (31 - row) as f32 / 32.0 + 0.5 / 32.0;
        let [through_alias, through_macro, one, up] = image.texel(8, row);
        assert!((through_alias - height).abs() < 1e-5, "the channel by an alias, row {row}: {through_alias}");
        assert!((through_macro - height).abs() < 1e-5, "a read in a macro turned over, row {row}: {through_macro}");
        assert!((up - height).abs() < 1e-5, "gl_FragCoord in a macro is y-up, row {row}: {up}");
        assert!((one - 1.0).abs() < 1e-6, "every construct means what GLSL says, row {row}: {one}");
    }
    let figures = common::reference_report(&preset, "image", &[]);
    assert!(figures["max_abs"].as_f64().is_some_and(|e| e < 1e-5), "the rewritten IR against f64: {figures}");
}

/// `step` of NaN as the site's GPUs give it, 0 (ANGLE's HLSL `x >= edge`),
/// where naga's SPIR-V `Step` on lavapipe gave 1 and the debugger 0: a ray
/// that misses a sphere (its `t` the square root of a negative) was a hit,
/// and Veach's MIS planks lit white. The vector forms keep their meaning.
const STEPS: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    float missed = sqrt(-1.0 - iMouse.x);
    vec2 uv = fragCoord / iResolution.xy;
    // The channel is read (the helper binds one); its green is the height, as uv.y.
    float up = texture(iChannel0, uv).g;
    fragColor = vec4(step(0.0, missed), step(vec2(0.5), uv).y, step(0.5, vec3(up)).z, 1.0);
}
";

#[test]
fn step_of_nan_is_zero_as_on_the_site_and_in_the_debugger() {
    let (_folder, preset, image) = rendered_on_a_gradient(STEPS);
    for row in 0..32 {
        let up = (31 - row) as f32 / 32.0 + 0.5 / 32.0;
        let [nan_step, vector, mixed, _] = image.texel(8, row);
        assert_eq!(nan_step, 0.0, "step(0, NaN), row {row}");
        let want = if up >= 0.5 { 1.0 } else { 0.0 };
        assert!(vector == want && mixed == want, "row {row}: {vector}, {mixed} against {want}");
    }
    let figures = common::reference_report(&preset, "image", &[]);
    assert!(figures["max_abs"].as_f64().is_some_and(|e| e == 0.0), "the GPU against f64: {figures}");
}
