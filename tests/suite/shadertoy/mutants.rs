//! Mutants of every Shadertoy pass of `../shared/shadertoy/` and `more/`
//! (with its Common code; a character deleted or replaced, as
//! `glsl_mutants.rs` makes them) through the whole check and, where one is
//! accepted, through the SPIR-V writer wgpu runs (`check_driver_writer`):
//! naga's frontend, validator and writer have each panicked on real
//! shaders, and a panic must come back as an error, never a crash. The run
//! prints how many mutants were accepted and refused.

use crate::common;
use crate::glsl::mutants::mutants;
use crate::limits_measured::site_passes;

use shaderlab::shader::{DriverLanguage, PassInterface, check_driver_writer, check_shader, shadertoy_channel_count};

/// Mutants of each pass: the corpus is 250 passes, so ten each keeps the test to half a minute.
const MUTANTS_PER_PASS: usize = 10;

#[test]
fn mutants_of_every_shared_shadertoy_pass_are_errors_never_a_crash() {
    let shared = common::project("../shared/shadertoy");
    let mut passes = Vec::new();
    for folder in ["json", "more/json"] {
        match shared.join(folder).is_dir() {
            true => passes.extend(site_passes(&shared.join(folder))),
            false => common::skipped("shadertoy_mutants", &format!("../shared/shadertoy/{folder}")),
        }
    }
    let (mut accepted, mut refused, mut crashed) = (0, 0, Vec::new());
    for (name, source) in &passes {
        for (at, mutant) in mutants(&source.text, MUTANTS_PER_PASS) {
            let mut mutated = source.clone();
            mutated.text = mutant;
            // As many inputs as the mutant's code reads, as import binds them.
            let common = mutated.common().map_or("", |common| common.text.as_str());
            let interface = PassInterface::Filter { inputs: shadertoy_channel_count(&[common, &mutated.text]) };
            let outcome = std::panic::catch_unwind(|| {
                check_shader(&mutated, interface)
                    .map(|checked| check_driver_writer(&checked.module, &checked.module_info, DriverLanguage::SpirV))
            });
            match outcome {
                Ok(Ok(Ok(()))) => accepted += 1,
                Ok(Ok(Err(_)) | Err(_)) => refused += 1,
                Err(_) => crashed.push(format!("{name} at byte {at}")),
            }
        }
    }
    println!("Shadertoy mutants: {} passes, {accepted} accepted, {refused} refused", passes.len());
    assert!(crashed.is_empty(), "the check crashed on {} mutants: {crashed:#?}", crashed.len());
}
