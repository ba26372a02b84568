//! Generated hostile shader text through the whole check, in each language:
//! nesting of every bracket and of braceless statements, macro chains that
//! double, recurse or loop, huge literals and lines, odd Unicode, NUL bytes,
//! CR and CRLF line ends, unterminated comments, a 10 MB file. Every case
//! must come back within `DEADLINE` as accepted or as an error at a line —
//! never a panic, an abort or a hang (the line ends are drawn too: CRLF,
//! CR alone, a backslash-newline inside a name). The cases are structure-aware: each
//! is a real shader of the language with one hostile part in its body or
//! before it, its size drawn from a seeded generator, so a failure names a
//! seed that reproduces it. CI runs `SHADERLAB_FUZZ_CASES` cases (60 unless
//! set); `SHADERLAB_FUZZ_CASES=5000 cargo test --test suite hostile_fuzz --
//! --nocapture` is the longer run.

use std::sync::mpsc::channel;
use std::time::{Duration, Instant};

use shaderlab::shader::{Language, PassInterface, ShaderSource, Shadertoy, check_shader};

use crate::hostile::text::{deep_parentheses, macro_bomb, nested_ifs};

/// Far past what any case takes here; a case still running then is hung.
const DEADLINE: Duration = Duration::from_secs(60);

/// A small seeded generator (xorshift64*): the same seed, the same case.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// A number in `low..high`, drawn towards the low end (log-uniform).
    fn size(&mut self, low: usize, high: usize) -> usize {
        let (low, high) = ((low.max(1) as f64).ln(), (high as f64).ln());
        let unit = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        (low + unit * (high - low)).exp() as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[(self.next() % items.len() as u64) as usize]
    }
}

/// One hostile part: what goes before the entry point, and what in its body
/// (where `v` is a float variable).
fn hostile_part(draw: &mut Draw, preprocessed: bool) -> (String, String) {
    let kinds = if preprocessed { 16 } else { 11 };
    match draw.next() % kinds {
        0 => (String::new(), format!("v += {};", deep_parentheses(draw.size(10, 60_000)))),
        1 => {
            let depth = draw.size(10, 60_000);
            (String::new(), format!("v += float[1]({}v{})[0];", "vec2(".repeat(depth), ", 1.0)".repeat(depth)))
        }
        2 => (String::new(), nested_ifs(draw.size(10, 20_000), "v")),
        3 => {
            let depth = draw.size(10, 20_000);
            (String::new(), format!("{}v += 1.0;", "if (v < 2.0) ".repeat(depth)))
        }
        4 => {
            let depth = draw.size(10, 20_000);
            (
                String::new(),
                format!(
                    "if (v < 0.0) {{ v = 0.0; }}{} else {{ v = 2.0; }}",
                    " else if (v < 1.0) { v = 1.0; }".repeat(depth)
                ),
            )
        }
        5 => (String::new(), format!("v = {}v;", "-".repeat(draw.size(10, 60_000)))),
        6 => (String::new(), format!("v = v{};", " + v".repeat(draw.size(10, 200_000)))),
        7 => (String::new(), format!("v += 1{}.0;", "0".repeat(draw.size(10, 100_000)))),
        8 => {
            let odd =
                ["\u{202e}", "\u{1f600}", "e\u{301}", "\u{feff}", "\u{0}", "\u{fffd}", "\u{10ffff}", "\r", "\u{2028}"];
            let mut text = String::new();
            for _ in 0..draw.size(1, 5_000) {
                text.push_str(draw.pick::<&str>(&odd));
                text.push_str(draw.pick::<&str>(&["v", " ", "+", ";", "\n", "//", "/*"]));
            }
            (String::new(), text)
        }
        9 => (String::new(), format!("/* {}", "never closed ".repeat(draw.size(1, 10_000)))),
        10 => (format!("// {}\n", "x".repeat(draw.size(1_000, 12_000_000))), String::new()),
        11 => (macro_bomb(draw.size(2, 64)), format!("v += B{};", 2)),
        12 => {
            let levels = draw.size(2, 64);
            (macro_bomb(levels), format!("v += B{levels};"))
        }
        13 => {
            // A chain: each macro is the one before twice, object-like.
            let levels = draw.size(2, 5_000);
            let mut text = "#define C0 1.0\n".to_string();
            for level in 1..levels {
                text.push_str(&format!("#define C{level} (C{0} + C{0})\n", level - 1));
            }
            (text, format!("v += C{};", levels - 1))
        }
        14 => {
            // Macros that name themselves and each other: no expansion loops.
            let text = "#define X X + 1.0\n#define P Q\n#define Q P\n#define F(a) F(a) + G(a)\n#define G(a) F(a)\n";
            (text.to_string(), "v += X + P + Q + F(v);".to_string())
        }
        _ => {
            let depth = draw.size(10, 20_000);
            (format!("{}{}", "#if 1\n".repeat(depth), "#endif\n".repeat(depth)), "v += 1.0;".to_string())
        }
    }
}

/// A shader of `language` around the hostile part, with line ends drawn.
fn shader(language: Language, (before, body): (String, String), draw: &mut Draw) -> (String, String) {
    let (name, text) = match language {
        Language::Shadertoy(_) => (
            "fuzz.glsl",
            format!(
                r#"{before}void mainImage(out vec4 fragColor, in vec2 fragCoord)
{{
    float v = 1.0;
    {body}
    fragColor = vec4(v);
}}
"#
            ),
        ),
        Language::Glsl => (
            "fuzz.frag",
            format!(
                r#"#version 450
{before}layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
void main()
{{
    float v = 1.0;
    {body}
    colour = vec4(v);
}}
"#
            ),
        ),
        Language::LegacyGlsl => (
            "fuzz.frag",
            format!(
                r#"#version 110
{before}varying vec2 uv;
void main()
{{
    float v = 1.0;
    {body}
    gl_FragColor = vec4(v);
}}
"#
            ),
        ),
        Language::Wgsl => (
            "fuzz.wgsl",
            format!(
                r#"{before}@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {{
    var v = 1.0;
    {body}
    return vec4<f32>(v);
}}
"#
            ),
        ),
    };
    // Line ends as naga's preprocessor reads them: CRLF, CR alone, and a
    // backslash-newline inside a name (which it joins).
    let text = match draw.next() % 5 {
        0 => text.replace('\n', "\r\n"),
        1 => text.replace('\n', "\r"),
        2 => text.replace("#define B", "#define B\\\n").replace("+= B", "+= B\\\r\n"),
        _ => text,
    };
    (name.to_string(), text)
}

/// What checking one case came to.
enum Outcome {
    Accepted,
    /// An error with a line.
    Refused,
    /// An error with no line, or a panic: what was said.
    Failed(String),
}

fn check(name: String, text: String, language: Language) -> Outcome {
    let source = ShaderSource { language, ..ShaderSource::new(name, text) };
    match std::panic::catch_unwind(|| check_shader(&source, PassInterface::Filter { inputs: 0 })) {
        Ok(Ok(_)) => Outcome::Accepted,
        Ok(Err(diagnostic)) if diagnostic.line.is_some() => Outcome::Refused,
        Ok(Err(diagnostic)) => Outcome::Failed(format!("no line: {}", diagnostic.render())),
        Err(_) => Outcome::Failed("a panic escaped the check".to_string()),
    }
}

#[test]
fn generated_hostile_text_is_accepted_or_an_error_at_a_line_in_bounded_time() {
    let cases: u64 = std::env::var("SHADERLAB_FUZZ_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(60);
    // `SHADERLAB_FUZZ_TRACE=1` names each seed before it runs, for a case that takes the process down.
    let trace = std::env::var_os("SHADERLAB_FUZZ_TRACE").is_some();
    let (mut accepted, mut refused, mut failures) = (0, 0, Vec::new());
    let mut slowest = (Duration::ZERO, 0);
    for seed in 1..=cases {
        let mut draw = Draw(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
        let language = *draw.pick(&[
            Language::Shadertoy(Shadertoy::default()),
            Language::Glsl,
            Language::LegacyGlsl,
            Language::Wgsl,
        ]);
        let part = hostile_part(&mut draw, language != Language::Wgsl);
        let (name, text) = shader(language, part, &mut draw);
        if trace {
            println!("seed {seed}: {language:?}, {} bytes", text.len());
        }
        let started = Instant::now();
        let (sender, outcome) = channel();
        std::thread::spawn(move || {
            let _ = sender.send(check(name, text, language));
        });
        match outcome.recv_timeout(DEADLINE) {
            Ok(Outcome::Accepted) => accepted += 1,
            Ok(Outcome::Refused) => refused += 1,
            Ok(Outcome::Failed(said)) => failures.push(format!("seed {seed} ({language:?}): {said}")),
            Err(_) => failures.push(format!("seed {seed} ({language:?}): no answer in {DEADLINE:?}")),
        }
        slowest = slowest.max((started.elapsed(), seed));
    }
    println!(
        "hostile fuzz: {cases} cases, {accepted} accepted, {refused} refused at a line; slowest {:.2} s (seed {})",
        slowest.0.as_secs_f64(),
        slowest.1
    );
    assert!(failures.is_empty(), "{failures:#?}");
    assert!(refused > 0, "no case was refused: the generator lost its edge");
}
