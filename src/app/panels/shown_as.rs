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
    /// The language and buffer the text was made from.
    made_of: Option<(TargetLanguage, String)>,
    /// The pass's code in that language, or why there is none; `None` before it is made.
    pub text: Option<Result<String, String>>,
}

impl ShownAs {
    /// Makes the text again where the language or `buffer` changed; `request`
    /// is the buffer as its pass compiles it (`None`: no pass uses the file).
    pub(crate) fn update(&mut self, buffer: &str, request: Option<CheckRequest>) {
        let Some(language) = self.language else { return };
        if self.made_of.as_ref().is_some_and(|(made, text)| *made == language && text == buffer) {
            return;
        }
        self.made_of = Some((language, buffer.to_string()));
        self.text = Some(match request {
            Some(request) => translated(&request, language),
            None => Err("no pass of the preset uses this file: there is nothing to translate".to_string()),
        });
    }
}

/// `request`'s module in `language`, each file of it after a line naming it.
fn translated(request: &CheckRequest, language: TargetLanguage) -> Result<String, String> {
    let checked = check_shader(&request.source, request.interface).map_err(|diagnostic| diagnostic.render())?;
    let (module, info) = as_compiled(&checked.module)?;
    let files = write_module(&module, &info, language, &[])?;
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
