//! The code panel's *Show as*: the pass the shown file belongs to, as
//! naga writes it for another engine (`shader::write_module`, what `export
//! --as` writes), read-only, made again from the buffer once it is
//! validated after a change. SPIR-V is binary: its words are shown in hex.

use std::fmt::Write as _;

use super::live_check::CheckRequest;
use crate::shader::{TargetLanguage, WrittenCode, as_compiled, check_shader, write_module};

/// What the panel shows instead of the source, where a language is chosen.
#[derive(Default)]
pub(crate) struct ShownAs {
    /// `None`: the source itself.
    pub language: Option<TargetLanguage>,
    /// What the text was made from: the language, and the pass's source as
    /// composed (its buffer, Common and vertex files) with the constants switched off.
    made_of: Option<(TargetLanguage, String)>,
    /// The pass's code in that language, or why there is none; `None` before it is made.
    pub text: Option<Result<String, String>>,
}

impl ShownAs {
    /// Makes the text again where the language or what it is made from
    /// changed; `request` is the buffer as its pass compiles it (`None`: no
    /// pass uses the file), `switched_off` the override constants the pass's
    /// values switch off.
    pub(crate) fn update(&mut self, request: Option<CheckRequest>, switched_off: &[String]) {
        let Some(language) = self.language else { return };
        let key = request.as_ref().map_or(String::new(), |request| {
            let companions = [request.source.vertex(), request.source.common()];
            let texts = companions.into_iter().flatten().map(|companion| companion.text.as_str());
            [request.source.text.as_str()]
                .into_iter()
                .chain(texts)
                .chain(switched_off.iter().map(String::as_str))
                .collect::<Vec<_>>()
                .join("\u{0}")
        });
        if self.made_of.as_ref().is_some_and(|(made, made_key)| *made == language && *made_key == key) {
            return;
        }
        self.made_of = Some((language, key));
        self.text = Some(match request {
            Some(request) => translated(&request, language, switched_off),
            None => Err("no pass of the preset uses this file: there is nothing to translate".to_string()),
        });
    }
}

/// `request`'s module in `language`, each file of it after a line naming it.
fn translated(request: &CheckRequest, language: TargetLanguage, switched_off: &[String]) -> Result<String, String> {
    let checked = check_shader(&request.source, request.interface).map_err(|diagnostic| diagnostic.render())?;
    let (module, info) = as_compiled(&checked.module)?;
    let files = write_module(&module, &info, language, switched_off)?;
    let mut text = String::new();
    for file in files {
        let entries: Vec<&str> = file.entry_points.iter().map(|(_, name)| name.as_str()).collect();
        let _ = writeln!(text, "// {} ({}): {}", language.title(), file.suffix, entries.join(", "));
        for note in &file.notes {
            let _ = writeln!(text, "// {note}");
        }
        match &file.code {
            WrittenCode::Text(code) => text.push_str(code),
            WrittenCode::Words(words) => {
                let _ = writeln!(text, "// {} words, little-endian (spirv-dis shows them as text)", words.len());
                for row in words.chunks(8) {
                    let row: Vec<String> = row.iter().map(|word| format!("{word:08x}")).collect();
                    text.push_str(&row.join(" "));
                    text.push('\n');
                }
            }
        }
        text.push('\n');
    }
    Ok(text)
}
