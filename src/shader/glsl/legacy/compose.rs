//! How a GLSL 1.10/1.20 file (`mod.rs`) becomes a composed shader: its
//! translated text, which keeps every byte of the author's in place, as a
//! segment of the author's file between the prelude and postlude it needs
//! (`prelude.rs`), which are the engine's; a scene pass's vertex file
//! after the fragment file, as for GLSL 4.50.

use crate::shader::{ComposedShader, Diagnostic, ShaderSource};

impl ComposedShader {
    /// GLSL 1.10/1.20 (`mod.rs`): each file's translated text, which
    /// keeps every byte of the author's in place, between the prelude and
    /// postlude it needs (`prelude.rs`), the vertex file after the
    /// fragment file as for GLSL 4.50.
    pub(in crate::shader) fn compose_legacy(&mut self, root: &ShaderSource) -> Result<(), Diagnostic> {
        use super::prelude::{Culprit, wrap};
        use super::{Refusal, scan};
        let refused = |source: &ShaderSource, refusal: Refusal| {
            Diagnostic::at(&source.display_name, &source.text, Some(refusal.span), refusal.message)
        };
        let vertex = root.vertex();
        if crate::shader::glsl::glsl_stage(&root.display_name) != Some(naga::ShaderStage::Fragment) {
            let message =
                "GLSL 1.10/1.20 is taken in a .frag file (a filter, or a scene pass with its .vert)".to_string();
            return Err(refused(root, Refusal { span: naga::Span::new(0, 1), message }));
        }
        if let Some(vertex) = vertex.filter(|vertex| vertex.language != root.language) {
            let message = "a scene pass's two files are written in one GLSL: both 1.10/1.20 or both 4.50".to_string();
            return Err(refused(vertex, Refusal { span: naga::Span::new(0, 1), message }));
        }
        let fragment = scan(&root.text, naga::ShaderStage::Fragment).map_err(|refusal| refused(root, refusal))?;
        let vertex_scan = match vertex {
            Some(source) => {
                Some(scan(&source.text, naga::ShaderStage::Vertex).map_err(|refusal| refused(source, refusal))?)
            }
            None => None,
        };
        let (fragment_wrapping, vertex_wrapping) =
            wrap(&fragment, vertex_scan.as_ref()).map_err(|culprit| match culprit {
                Culprit::Fragment(refusal) => refused(root, refusal),
                Culprit::Vertex(refusal) => refused(vertex.unwrap_or(root), refusal),
            })?;
        self.legacy_stage(root, &fragment.text, fragment_wrapping)?;
        if let (Some(source), Some(scan), Some(wrapping)) = (vertex, vertex_scan, vertex_wrapping) {
            if !self.text.ends_with('\n') {
                self.text.push('\n');
            }
            self.vertex_start = Some(self.text.len());
            self.legacy_stage(source, &scan.text, wrapping)?;
        }
        Ok(())
    }

    /// One legacy file's translated `text` between its prelude and postlude.
    fn legacy_stage(
        &mut self,
        source: &ShaderSource,
        text: &str,
        wrapping: super::prelude::Wrapping,
    ) -> Result<(), Diagnostic> {
        let what = "what shaderlab adds to run it as GLSL 4.50";
        self.splice_generated(wrapping.prelude, source, what)?;
        if !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        self.open_segment(source, false, 0);
        self.text.push_str(text);
        if !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        self.splice_generated(wrapping.postlude, source, what)
    }
}
