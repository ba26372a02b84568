//! The command line (its contract is in the book's `docs/cli/`); nothing else lives here.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use shaderlab::commands::{
    bench, check, debug, diff, export, import, record, reference, render, render_sound, stress, watch,
};
use shaderlab::gpu::{GpuContext, GpuError};
use shaderlab::job::{JobOptions, KeyScript};
use shaderlab::shader::TargetLanguage;

/// A shader workbench: passes as data, every texture inspectable.
#[derive(Parser)]
#[command(name = "shaderlab", version, about)]
struct Cli {
    /// The preset the editor opens.
    #[arg(long, default_value = "presets/bloom.ron")]
    preset: PathBuf,
    /// Save a screenshot of the editor window and exit.
    #[arg(long, value_name = "FILE.png")]
    screenshot: Option<PathBuf>,
    /// Repaint every frame, record UI frames once the first pictures are on
    /// screen, write their times (total and parts, ms) to FILE.json and exit.
    #[arg(long, value_name = "FILE.json")]
    frame_stats: Option<PathBuf>,
    /// With --frame-stats: how many UI frames to record.
    #[arg(long, default_value_t = 300, requires = "frame_stats")]
    frame_stats_frames: usize,
    /// With --frame-stats: what happens meanwhile.
    #[arg(long, value_enum, default_value = "idle", requires = "frame_stats")]
    frame_stats_scenario: shaderlab::app::Scenario,
    /// With --frame-stats: the tab in front of the viewport's dock node.
    #[arg(long, value_enum, default_value = "viewport", requires = "frame_stats")]
    frame_stats_tab: shaderlab::app::FrontTab,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render a preset to PNG/EXR files without a window.
    Render {
        preset: PathBuf,
        /// A .png or .exr file for one pass, or a folder for several.
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        options: RenderArgs,
        /// Print one JSON object describing the render on stdout.
        #[arg(long)]
        json: bool,
        /// Render the first frame N times untimed before the frames proper,
        /// which start again from zero: the passes' times are then the
        /// driver's steady state, not its first draw of each pipeline.
        #[arg(long, value_name = "N", default_value_t = 0)]
        warm: u32,
    },
    /// Export a preset to a folder that renders on its own: the preset, its
    /// shaders and files, every pass as PNG and EXR, and manifest.json.
    Export {
        preset: PathBuf,
        #[arg(long)]
        dir: PathBuf,
        /// Output size, WIDTHxHEIGHT.
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
        /// Also every pass in this language for other engines (repeatable):
        /// wgsl (with preset-wgsl.ron), glsl, spirv, msl or hlsl.
        #[arg(long = "as", value_name = "LANGUAGE", value_parser = parse_language)]
        languages: Vec<TargetLanguage>,
    },
    /// Render, then re-render on every save of a shader in use, printing one
    /// JSON line per event; errors keep the last good output.
    Watch {
        preset: PathBuf,
        /// A .png or .exr file for one pass, or a folder for several.
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        options: RenderArgs,
    },
    /// Measure the bloom's blur variants, run time against error, and write a CSV and a plot.
    Bench {
        /// Sizes to measure (repeatable); default 320x180, 640x360, 1280x720,
        /// 1920x1080 and 3840x2160.
        #[arg(long = "size", value_parser = parse_size)]
        sizes: Vec<(u32, u32)>,
        /// Variants (the bloom node's methods) to measure (repeatable); default all.
        #[arg(long = "variant")]
        variants: Vec<String>,
        /// A setting of the bloom node every variant runs (`bloom.sigma=a,b,c`,
        /// `bloom.weights=…`, `bloom.threshold=…`); the target follows it.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
        /// An image to bloom instead of the pictures (PNG, JPEG or EXR).
        #[arg(long)]
        input: Option<PathBuf>,
        /// Pictures of the set to measure each variant's error on (repeatable):
        /// scene, texels, disks, soft, lines, wide, noise; default all, the
        /// worst reported; the first is also the one timed.
        #[arg(long = "picture")]
        pictures: Vec<String>,
        /// Write one CSV row per size and variant.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Write a log-log plot of time against error.
        #[arg(long, value_name = "FILE.png")]
        plot: Option<PathBuf>,
        /// Timed frames per variant and size, after two warm-up frames (one
        /// for a variant slower than 2 s a frame); a variant's frames stop
        /// past 15 s of them, three at least; 0 measures the errors only.
        #[arg(long, default_value_t = 10)]
        frames: usize,
        /// Also sweep σ from 2 to 64 pixels at the first size.
        #[arg(long)]
        sigma_sweep: bool,
        /// Instead: render bloom.ron this many frames at the first size (default
        /// 64x64) and fail if live GPU objects or host memory grew.
        #[arg(long, value_name = "FRAMES")]
        soak: Option<usize>,
    },
    /// Run every preset and variant under hostile inputs; exit non-zero if a case fails.
    Stress {
        /// Print one JSON object instead of the table.
        #[arg(long)]
        json: bool,
    },
    /// Compare image B with image A (PNG or EXR): max abs, mean abs, rel RMS,
    /// PSNR and FLIP. Exit 0 within the limits given, 1 above one, 2 on an error.
    Diff {
        a: PathBuf,
        b: PathBuf,
        /// Print one JSON object instead of the table.
        #[arg(long)]
        json: bool,
        /// Write FLIP's error map as a heat map (magma).
        #[arg(long, value_name = "OUT.png")]
        heatmap: Option<PathBuf>,
        /// Fail (exit 1) when FLIP's mean is above this.
        #[arg(long, value_name = "X")]
        max_flip: Option<f64>,
        /// Fail (exit 1) when the relative RMS error is above this.
        #[arg(long, value_name = "X")]
        max_rel_rms: Option<f64>,
    },
    /// Evaluate one pixel of a filter pass on the CPU, in f32 and exactly (f64):
    /// the trace of named values, the result beside the GPU's texel, the first fault.
    Debug {
        preset: PathBuf,
        /// The filter pass.
        #[arg(long)]
        pass: String,
        /// The texel, X,Y in the pass's texels, y down.
        #[arg(long, value_parser = parse_pixel, value_name = "X,Y")]
        pixel: (u32, u32),
        /// Print one JSON object instead of the listing.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        replay: ReplayArgs,
    },
    /// Evaluate a filter pass exactly (f64) at every texel, write it as an EXR
    /// and print the GPU's error against it.
    Reference {
        preset: PathBuf,
        /// The filter pass.
        #[arg(long)]
        pass: String,
        /// The EXR to write the exact evaluation to.
        #[arg(short, long, value_name = "OUT.exr")]
        output: PathBuf,
        /// Print one JSON object instead of a line.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        replay: ReplayArgs,
    },
    /// Validate a preset's shaders, or WGSL files, with naga.
    Check {
        #[arg(required = true)]
        paths: Vec<PathBuf>,
    },
    /// A clip of the preset's output: OUT.gif, OUT.mp4 (through ffmpeg) or a
    /// folder of numbered PNGs; frame i at i / fps seconds.
    Record {
        preset: PathBuf,
        #[arg(short, long, value_name = "OUT.gif|OUT.mp4|DIR")]
        output: PathBuf,
        /// How many frames.
        #[arg(long, value_name = "N", default_value_t = 60)]
        frames: u32,
        /// Frames a second.
        #[arg(long, value_name = "F", default_value_t = 30.0)]
        fps: f32,
        /// Output size, WIDTHxHEIGHT.
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
        /// The date the Frame carries (iDate), UTC: YYYY-MM-DDTHH:MM:SS (default: now).
        #[arg(long, value_name = "YYYY-MM-DDTHH:MM:SS", value_parser = parse_date)]
        date: Option<[f32; 4]>,
        /// Key presses for the keyboard passes: "t=0.5:down:32,t=0.7:up:32" (a
        /// keyCode or a name: Space, Left, A, Num7) or a file of such lines.
        #[arg(long, value_name = "SCRIPT", value_parser = KeyScript::from_argument, default_value = "", hide_default_value = true)]
        keys: KeyScript,
        /// Also write the preset's sound (its Sound pass) for as long as the
        /// clip lasts, a 16-bit stereo WAV; an MP4 carries it too.
        #[arg(long, value_name = "OUT.wav")]
        audio: Option<PathBuf>,
    },
    /// A preset's Sound pass (the site's mainSound) rendered on the GPU to a
    /// 16-bit stereo WAV at 44 100 Hz.
    RenderSound {
        preset: PathBuf,
        #[arg(short, long, value_name = "OUT.wav")]
        output: PathBuf,
        /// How many seconds, from the first sample (at most 600).
        #[arg(long, value_name = "S", default_value_t = 10.0)]
        seconds: f32,
        /// The Sound pass's size, WIDTHxHEIGHT: the samples rendered at a time (default: the preset's).
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
    },
    /// A Shadertoy shader (FILE.glsl, one Image pass) or the site's JSON (all
    /// its passes) as a preset folder: DIR/preset.ron.
    Import {
        file: PathBuf,
        /// The folder to write (replaced only once the import is complete).
        #[arg(short, long, value_name = "DIR")]
        output: PathBuf,
    },
}

/// How `debug` and `reference` render the preset before they replay a pass.
#[derive(clap::Args)]
struct ReplayArgs {
    /// Output size, WIDTHxHEIGHT.
    #[arg(long, value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// PASS.PARAM=VALUE, or camera.*, light.*, material.* (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// PASS=FILE: the pass's output is the image's pixels (repeatable).
    #[arg(long = "input", value_name = "PASS=FILE")]
    inputs: Vec<String>,
    #[command(flatten)]
    clock: ClockArgs,
}

impl From<ReplayArgs> for JobOptions {
    fn from(args: ReplayArgs) -> Self {
        Self {
            size: args.size,
            sets: args.sets,
            inputs: args.inputs,
            frames: args.clock.frames,
            time: args.clock.time,
            date: args.clock.date,
            keys: args.clock.keys,
            ..Default::default()
        }
    }
}

/// When a render happens: how many frames, the last one's time, the date.
#[derive(clap::Args)]
struct ClockArgs {
    /// Render N frames (time += 1/60 s, the frame counter += 1 each); the last is the one used.
    #[arg(long, value_name = "N", default_value_t = 1)]
    frames: u32,
    /// The time of the (last) frame in seconds; its iFrame is N − 1 (default: frame i at i/60 s).
    #[arg(long, value_name = "SECONDS")]
    time: Option<f32>,
    /// The date the Frame carries (iDate), UTC: YYYY-MM-DDTHH:MM:SS (default: now).
    #[arg(long, value_name = "YYYY-MM-DDTHH:MM:SS", value_parser = parse_date)]
    date: Option<[f32; 4]>,
    /// Key presses for the keyboard passes: "t=0.5:down:32,t=0.7:up:32" (a
    /// keyCode or a name: Space, Left, A, Num7) or a file of such lines.
    #[arg(long, value_name = "SCRIPT", value_parser = KeyScript::from_argument, default_value = "", hide_default_value = true)]
    keys: KeyScript,
}

fn parse_date(text: &str) -> Result<[f32; 4], String> {
    let fail = || format!("{text:?}: expected YYYY-MM-DDTHH:MM:SS, for example 2025-01-01T12:00:00");
    let (day, time) = text.split_once(['T', ' ']).unwrap_or((text, "00:00:00"));
    let numbers = |part: &str, separator: char| -> Result<Vec<u32>, String> {
        part.split(separator).map(|n| n.parse::<u32>().map_err(|_| fail())).collect()
    };
    let (day, time) = (numbers(day, '-')?, numbers(time.trim_end_matches('Z'), ':')?);
    match (day.as_slice(), time.as_slice()) {
        (&[year, month @ 1..=12, day @ 1..=31], &[hour @ 0..=23, minute @ 0..=59, second @ 0..=60]) => {
            Ok([year as f32, (month - 1) as f32, day as f32, (hour * 3600 + minute * 60 + second) as f32])
        }
        _ => Err(fail()),
    }
}

#[derive(clap::Args)]
struct RenderArgs {
    /// Output size, WIDTHxHEIGHT.
    #[arg(long, value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// A pass to write (repeatable), or `all`.
    #[arg(long = "pass", value_name = "NAME|all")]
    passes: Vec<String>,
    /// PASS.PARAM=VALUE, or camera.*, light.*, material.* (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// PASS=FILE: the pass's output is the image's pixels (repeatable).
    #[arg(long = "input", value_name = "PASS=FILE")]
    inputs: Vec<String>,
    /// A built-in model or an OBJ file.
    #[arg(long, value_name = "NAME|PATH")]
    model: Option<String>,
    #[command(flatten)]
    clock: ClockArgs,
}

impl From<RenderArgs> for JobOptions {
    fn from(args: RenderArgs) -> Self {
        Self {
            size: args.size,
            passes: args.passes,
            sets: args.sets,
            inputs: args.inputs,
            model: args.model,
            frames: args.clock.frames,
            time: args.clock.time,
            date: args.clock.date,
            keys: args.clock.keys,
        }
    }
}

fn parse_pixel(text: &str) -> Result<(u32, u32), String> {
    let (x, y) = text.split_once(',').ok_or("expected X,Y, for example 10,20")?;
    let parse = |part: &str| part.trim().parse::<u32>().ok();
    match (parse(x), parse(y)) {
        (Some(x), Some(y)) => Ok((x, y)),
        _ => Err(format!("{text:?}: X and Y must be whole numbers from 0")),
    }
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (width, height) = text.split_once(['x', 'X']).ok_or("expected WIDTHxHEIGHT, for example 512x512")?;
    let parse = |part: &str| part.trim().parse::<u32>().ok().filter(|&n| n > 0);
    match (parse(width), parse(height)) {
        (Some(width), Some(height)) => Ok((width, height)),
        _ => Err(format!("{text:?}: width and height must be whole numbers above 0")),
    }
}

fn parse_language(text: &str) -> Result<TargetLanguage, String> {
    TargetLanguage::named(text).ok_or_else(|| {
        let names: Vec<&str> = TargetLanguage::ALL.iter().map(|language| language.name()).collect();
        format!("{text:?} is not a language export writes; it writes {}", names.join(", "))
    })
}

/// Exit status when no GPU adapter exists at all.
const NO_ADAPTER: u8 = 2;

/// Exit status of `diff` when the images could not be compared (1 is a limit exceeded).
const DIFF_TROUBLE: u8 = 2;

/// Exit status when the GPU was lost while the command ran.
const DEVICE_LOST: u8 = 3;

/// The exit status of a failed command: 2 without an adapter, 3 when the
/// device was lost, 1 otherwise.
fn exit_status(error: &anyhow::Error) -> u8 {
    let gpu_error = error.chain().find_map(|cause| {
        cause
            .downcast_ref::<GpuError>()
            .or_else(|| cause.downcast_ref::<shaderlab::graph::GraphError>().and_then(|error| error.gpu()))
            .or_else(|| cause.downcast_ref::<shaderlab::job::JobError>().and_then(|error| error.gpu()))
            .or_else(|| cause.downcast_ref::<shaderlab::bench::BenchError>().and_then(|error| error.gpu()))
    });
    match gpu_error {
        Some(GpuError::NoAdapter(_)) => NO_ADAPTER,
        Some(GpuError::DeviceLost(_)) => DEVICE_LOST,
        _ => 1,
    }
}

/// Mesa's window-system code warns on every device when `XDG_RUNTIME_DIR`
/// is unset, which reaches a user's terminal from tools that open no window:
/// give them a private one (the editor keeps the session's, whatever it is).
fn private_runtime_dir() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|dir| !dir.is_empty()) {
        return;
    }
    let user = std::env::var("USER").unwrap_or_else(|_| "user".into());
    let dir = std::env::temp_dir().join(format!("shaderlab-runtime-{user}"));
    let made = std::fs::create_dir_all(&dir).is_ok() && {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700)).is_ok()
    };
    if made {
        // SAFETY: called first thing in `main`, before any thread exists that could read the environment.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
    }
}

/// Output piped into `head` and closed early ends the process quietly, as it
/// ends `cat`: Rust ignores SIGPIPE, and then `println!` panics on the broken pipe.
fn die_quietly_on_a_closed_pipe() {
    // SAFETY: called first thing in `main`, before any thread exists; SIG_DFL is always a valid disposition.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn main() -> ExitCode {
    die_quietly_on_a_closed_pipe();
    if std::env::args_os().nth(1).is_some_and(|first| !first.to_string_lossy().starts_with('-')) {
        private_runtime_dir();
    }
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn,wgpu_hal=error,naga=error"))
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        None => {
            let frame_stats = cli.frame_stats.map(|path| shaderlab::app::FrameStatsRequest {
                path,
                frames: cli.frame_stats_frames.max(1),
                scenario: cli.frame_stats_scenario,
                tab: cli.frame_stats_tab,
            });
            shaderlab::app::run(&cli.preset, cli.screenshot, frame_stats).map_err(anyhow::Error::from)
        }
        Some(Command::Import { file, output }) => import::run(&file, &output),
        Some(Command::Check { paths }) => {
            return if check::run(&paths) { ExitCode::SUCCESS } else { ExitCode::FAILURE };
        }
        Some(Command::Diff { a, b, json, heatmap, max_flip, max_rel_rms }) => {
            let args = diff::DiffArgs { a, b, json, heatmap, max_flip, max_rel_rms };
            return match diff::run(&args, &mut std::io::stdout()) {
                Ok(true) => ExitCode::SUCCESS,
                Ok(false) => ExitCode::FAILURE,
                Err(error) => {
                    eprintln!("error: {error:#}");
                    ExitCode::from(DIFF_TROUBLE)
                }
            };
        }
        Some(Command::Watch { preset, output, options }) => GpuContext::new_headless()
            .map_err(anyhow::Error::from)
            .and_then(|gpu| watch::run(&gpu, &preset, &output, &options.into(), &mut std::io::stdout())),
        Some(Command::Bench { sizes, soak: Some(frames), .. }) => GpuContext::new_headless()
            .map_err(anyhow::Error::from)
            .and_then(|gpu| bench::run_soak(&gpu, sizes.first().copied().unwrap_or((64, 64)), frames)),
        Some(Command::Bench { sizes, variants, sets, input, pictures, csv, plot, frames, sigma_sweep, soak: None }) => {
            let sizes = if sizes.is_empty() { shaderlab::bench::DEFAULT_SIZES.to_vec() } else { sizes };
            let outputs = bench::BenchOutputs { csv, plot, sigma_sweep };
            shaderlab::bench::pictures_named(&pictures).map_err(anyhow::Error::from).and_then(|pictures| {
                let target_cache = Some(shaderlab::bench::cache_folder());
                let options =
                    shaderlab::bench::BenchOptions { sizes, variants, sets, input, pictures, frames, target_cache };
                let gpu = GpuContext::new_headless()?;
                bench::run_bench(&gpu, &options, &outputs).map(|_| ())
            })
        }
        Some(Command::Debug { preset, pass, pixel, json, replay }) => {
            let options = replay.into();
            GpuContext::new_headless()
                .map_err(anyhow::Error::from)
                .and_then(|gpu| debug::run(&gpu, &preset, &options, &pass, pixel, json))
        }
        Some(Command::Reference { preset, pass, output, json, replay }) => {
            let options = replay.into();
            GpuContext::new_headless()
                .map_err(anyhow::Error::from)
                .and_then(|gpu| reference::run(&gpu, &preset, &options, &pass, &output, json))
        }
        Some(Command::Stress { json }) => {
            GpuContext::new_headless().map_err(anyhow::Error::from).and_then(|gpu| stress::run(&gpu, json))
        }
        Some(Command::Record { preset, output, frames, fps, size, date, keys, audio }) => {
            GpuContext::new_headless().map_err(anyhow::Error::from).and_then(|gpu| {
                let options = JobOptions { size, date, keys, ..Default::default() };
                record::run(&gpu, &preset, (&output, frames, fps), audio.as_deref(), &options)
            })
        }
        Some(Command::RenderSound { preset, output, seconds, size }) => {
            GpuContext::new_headless().map_err(anyhow::Error::from).and_then(|gpu| {
                let options = JobOptions { size, ..Default::default() };
                render_sound::run(&gpu, &preset, &output, seconds, &options)
            })
        }
        Some(Command::Export { preset, dir, size, languages }) => {
            GpuContext::new_headless().map_err(anyhow::Error::from).and_then(|gpu| {
                let options = JobOptions { size, ..Default::default() };
                export::run(&gpu, &preset, (&dir, &languages), &options)
            })
        }
        Some(Command::Render { preset, output, options, json, warm }) => GpuContext::new_headless()
            .map_err(anyhow::Error::from)
            .and_then(|gpu| render::run(&gpu, &preset, &output, (&options.into(), warm), json)),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::from(exit_status(&error))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use shaderlab::graph::GraphError;
    use shaderlab::job::JobError;

    #[test]
    fn a_lost_device_exits_3_however_deep_the_error_is() {
        let lost = || GraphError::Gpu(GpuError::DeviceLost("Destroyed".into()));
        assert_eq!(exit_status(&anyhow::Error::from(JobError::from(lost()))), DEVICE_LOST);
        let build = JobError::Build { preset: "p.ron".into(), error: Box::new(lost()) };
        assert_eq!(exit_status(&anyhow::Error::from(build).context("rendering")), DEVICE_LOST);
        assert_eq!(exit_status(&anyhow::Error::from(GpuError::NoAdapter("none".into()))), NO_ADAPTER);
        assert_eq!(exit_status(&anyhow::anyhow!("anything else")), 1);
    }
}
