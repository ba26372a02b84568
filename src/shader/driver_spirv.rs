//! The SPIR-V a Vulkan driver runs for a pass, written here instead of
//! inside wgpu where the adapter takes SPIR-V as it is
//! (`wgpu::Features::PASSTHROUGH_SHADERS`), so that the short loops
//! (`short_loops`) reach the driver marked `Unroll`: naga's writer marks
//! no loop, and Mesa's SPIR-V path leaves rolled a short loop its GLSL
//! path unrolls (#42).
//!
//! The module is written as wgpu's Vulkan backend writes it — out-of-bounds
//! indices clamped, every loop bounded, integer division checked — from the
//! module naga validated, inside the panic boundary and on the deep stack.
//! The one change is the loop-control mask of the loops found short. A
//! module with pipeline-overridable constants is left to wgpu, which gives
//! them their values per pipeline.

use super::caught::catch_panic;
use super::short_loops::short_loops;
use super::worker::on_deep_stack;

/// SPIR-V's `OpLoopMerge` opcode and its loop-control bit `Unroll`.
const OP_LOOP_MERGE: u32 = 246;
const LOOP_CONTROL_UNROLL: u32 = 0x1;
/// The words of a SPIR-V module's header, before its first instruction.
const HEADER_WORDS: usize = 5;

/// The words of `module`, every entry point in one module, with its short
/// loops marked `Unroll`: `None` where it has no short loop (or has
/// overridable constants), and wgpu writes it as usual; an error where the
/// validator or the writer fails or panics.
pub fn driver_spirv(module: &naga::Module) -> Result<Option<Vec<u32>>, String> {
    let short = short_loops(module);
    if !short.contains(&true) || !module.overrides.is_empty() {
        return Ok(None);
    }
    let written = on_deep_stack(|| {
        catch_panic(|| {
            // The module the pass compiles, as it is now (compacted, its tiles marked).
            let info =
                naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
                    .validate(module)
                    .map_err(|error| format!("naga's validator refused the module it had accepted: {error}"))?;
            naga::back::spv::write_vec(module, &info, &options(), None).map_err(|error| error.to_string())
        })
    });
    let mut words = written.and_then(|caught| caught).and_then(|written| written)?;
    mark_unrolled(&mut words, &short);
    Ok(Some(words))
}

/// Marks `Unroll` the short loops of `words`, naga's SPIR-V of the whole
/// of `module` (what `export --as spirv` writes, so that an engine's driver
/// gets the loops as shaderlab's does).
pub(super) fn mark_short_loops(words: &mut [u32], module: &naga::Module) {
    mark_unrolled(words, &short_loops(module));
}

/// What wgpu's Vulkan backend gives naga's writer (the options the driver
/// check and the export use: bounds clamped, loops bounded, integer division
/// checked), for SPIR-V 1.0, which every Vulkan takes.
fn options() -> naga::back::spv::Options<'static> {
    naga::back::spv::Options { lang_version: (1, 0), ..super::writers::spirv_options() }
}

/// Sets `Unroll` on the loop-control mask of each `OpLoopMerge` whose loop
/// `short` marks, the k-th merge for the k-th loop. Where the module holds
/// another number of merges than `short` has loops (a writer that emits a
/// loop of its own, or drops dead code), no loop is marked: a mark on the
/// wrong loop could unroll a long one.
fn mark_unrolled(words: &mut [u32], short: &[bool]) {
    let merges = loop_merges(words);
    if merges.len() != short.len() {
        return;
    }
    for (at, _) in merges.into_iter().zip(short).filter(|(_, short)| **short) {
        // Operands: merge block, continue target, loop control.
        if words[at + 3] == 0 {
            words[at + 3] = LOOP_CONTROL_UNROLL;
        }
    }
}

/// Where each `OpLoopMerge` starts, in order.
fn loop_merges(words: &[u32]) -> Vec<usize> {
    let mut merges = Vec::new();
    let mut at = HEADER_WORDS;
    while at < words.len() {
        let (count, opcode) = ((words[at] >> 16) as usize, words[at] & 0xffff);
        if count == 0 || at + count > words.len() {
            return Vec::new();
        }
        if opcode == OP_LOOP_MERGE && count >= 4 {
            merges.push(at);
        }
        at += count;
    }
    merges
}

#[cfg(test)]
mod tests {
    use super::*;

    fn module_of(glsl: &str) -> (naga::Module, naga::valid::ModuleInfo) {
        let mut frontend = naga::front::glsl::Frontend::default();
        let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
        let module = frontend.parse(&options, glsl).expect("parses");
        let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
            .validate(&module)
            .expect("valid");
        (module, info)
    }

    fn loop_controls(words: &[u32]) -> Vec<u32> {
        loop_merges(words).into_iter().map(|at| words[at + 3]).collect()
    }

    fn controls_of(body: &str) -> Vec<u32> {
        let glsl = format!(
            "#version 450\nlayout(location = 0) out vec4 colour;\nlayout(location = 0) in vec2 uv;\n\
             float f(float x) {{ float s = 0.0; for (int k = 0; k < 50; k++) {{ s += sin(x * float(k)); }} return s; }}\n\
             void main() {{ vec3 c = vec3(0.0); {body} colour = vec4(c, 1.0); }}\n"
        );
        let (module, info) = module_of(&glsl);
        match driver_spirv(&module).expect("written") {
            Some(words) => loop_controls(&words),
            None => loop_controls(&naga::back::spv::write_vec(&module, &info, &options(), None).expect("written")),
        }
    }

    #[test]
    fn a_loop_of_three_bounces_is_marked_and_a_long_one_is_not() {
        // The function's 50-step loop comes first in the module, the pass's after it.
        assert_eq!(controls_of("for (float i = 0.0; i < 3.0; ++i) { c += sin(c * i + uv.x); }"), [0, 1]);
        assert_eq!(controls_of("for (int i = 0; i < 9; i++) { c += sin(c + uv.x); }"), [0, 0]);
        assert_eq!(controls_of("for (int i = 8; i >= 1; i -= 2) { c += cos(c + uv.y); }"), [0, 1]);
        assert_eq!(controls_of("for (uint i = 0u; i != 4u; i++) { c.x += uv.x; }"), [0, 1]);
    }

    #[test]
    fn a_bound_named_by_a_constant_is_known() {
        let (module, _) = module_of(
            "#version 450\nlayout(location = 0) out vec4 colour;\nconst int BOUNCES = 3;\n\
             void main() { float s = 0.0; for (int i = 0; i < BOUNCES; i++) { s += sin(s); } colour = vec4(s); }\n",
        );
        assert_eq!(loop_controls(&driver_spirv(&module).expect("written").expect("a short loop")), [1]);
    }

    #[test]
    fn a_loop_whose_count_is_not_known_from_the_text_is_not_marked() {
        // The limit is a uniform-like value, the body moves the counter, the counter is lent.
        assert_eq!(controls_of("for (int i = 0; i < int(uv.x * 4.0); i++) { c += 0.1; }"), [0, 0]);
        assert_eq!(controls_of("for (int i = 0; i < 3; i++) { c += 0.1; if (c.x > 0.5) { i += 1; } }"), [0, 0]);
        assert_eq!(controls_of("float s = 0.0; for (int i = 0; i < int(s); i++) { c += 0.1; }"), [0, 0]);
    }

    #[test]
    fn a_short_loop_around_a_loop_or_a_call_holding_one_is_not_marked() {
        assert_eq!(
            controls_of("for (int i = 0; i < 2; i++) { for (int j = 0; j < 2; j++) { c += float(i * j); } }"),
            [0, 0, 1]
        );
        assert_eq!(controls_of("for (int i = 0; i < 2; i++) { c += f(float(i)); }"), [0, 0]);
    }

    #[test]
    fn a_short_loop_with_a_body_too_large_to_copy_is_not_marked() {
        let large: String = (0..700).map(|k| format!("c = sin(c * {k}.5 + uv.x);")).collect();
        assert_eq!(controls_of(&format!("for (int i = 0; i < 3; i++) {{ {large} }}")), [0, 0]);
    }

    #[test]
    fn merges_of_another_count_than_the_loops_mark_nothing() {
        let (module, info) = module_of(
            "#version 450\nlayout(location = 0) out vec4 colour;\n\
             void main() { float s = 0.0; for (int i = 0; i < 3; i++) { s += 1.0; } colour = vec4(s); }\n",
        );
        let mut words = naga::back::spv::write_vec(&module, &info, &options(), None).expect("written");
        mark_unrolled(&mut words, &[true, true]);
        assert_eq!(loop_controls(&words), [0]);
        mark_unrolled(&mut words, &[true]);
        assert_eq!(loop_controls(&words), [1]);
    }
}
