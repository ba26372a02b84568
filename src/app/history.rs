//! Undo and redo of everything the editor changes in a preset — parameter
//! values, the camera, light and material, the passes, the size. A step keeps
//! the whole preset as it was before the change (presets are a few kilobytes),
//! so undoing a step restores parameters and graph edits alike. Changes to
//! one thing in a row — the frames of a slider drag or a camera orbit — are
//! one step, until the editor closes it (the pointer is released).

use super::workbench::Workbench;
use crate::preset::Preset;

/// How many steps are kept.
const LIMIT: usize = 200;

/// The undo and redo stacks.
#[derive(Debug, Default)]
pub struct History {
    undo: Vec<Preset>,
    redo: Vec<Preset>,
    /// What the open step is changing: further changes to it join the step.
    open: Option<String>,
}

impl History {
    /// Records `before`, the preset as it is before a change to `what`
    /// (`None`: a change that is a step on its own). A change to what the
    /// open step is changing joins it instead.
    pub fn record(&mut self, before: &Preset, what: Option<&str>) {
        if what.is_some() && what == self.open.as_deref() {
            return;
        }
        self.undo.push(before.clone());
        if self.undo.len() > LIMIT {
            self.undo.remove(0);
        }
        self.redo.clear();
        self.open = what.map(str::to_string);
    }

    /// Ends the open step: the next change is a step of its own.
    pub fn close(&mut self) {
        self.open = None;
    }

    /// The preset to go back to from `current`, which redo will return to.
    pub fn undo(&mut self, current: &Preset) -> Option<Preset> {
        let previous = self.undo.pop()?;
        self.redo.push(current.clone());
        self.open = None;
        Some(previous)
    }

    /// The preset undone last, `current` going back on the undo stack.
    pub fn redo(&mut self, current: &Preset) -> Option<Preset> {
        let next = self.redo.pop()?;
        self.undo.push(current.clone());
        self.open = None;
        Some(next)
    }

    /// Whether there is a step to undo, and one to redo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    pub(crate) fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Forgets every step (another preset was opened).
    pub fn clear(&mut self) {
        *self = Self::default();
    }
}

impl Workbench {
    /// Undoes the last step (a parameter drag, a camera move, a graph edit).
    pub fn undo(&mut self) {
        let current = self.preset().clone();
        if let Some(previous) = self.history.undo(&current) {
            self.restore(previous);
        }
    }

    /// Redoes the step undone last.
    pub fn redo(&mut self) {
        let current = self.preset().clone();
        if let Some(next) = self.history.redo(&current) {
            self.restore(next);
        }
    }

    /// Makes `preset` the one edited: through the running renderer where
    /// only values and the scene differ, else by a rebuild.
    fn restore(&mut self, preset: Preset) {
        let structure = |preset: &Preset| {
            let mut bare = preset.clone();
            bare.scene = Default::default();
            bare.passes.iter_mut().for_each(|pass| pass.params.clear());
            bare
        };
        let result = match self.renderer.as_deref_mut() {
            Some(renderer) if structure(self.document.authored()) == structure(&preset) => {
                let document = &mut self.document;
                let changed: Vec<_> = preset
                    .passes
                    .iter()
                    .zip(&document.authored().passes)
                    .filter(|(wanted, now)| wanted.params != now.params)
                    .map(|(wanted, _)| (wanted.name.clone(), wanted.params.clone()))
                    .collect();
                changed
                    .into_iter()
                    .try_for_each(|(pass, values)| document.set_params(renderer, &self.gpu, &pass, values))
                    .and_then(|()| document.set_scene(renderer, &self.gpu, preset.scene.clone()))
            }
            _ => self.build(&preset).map(|(document, renderer)| {
                self.pass_errors.clear();
                self.install(document, renderer);
            }),
        };
        if let Err(error) = result {
            self.error(format!("undo or redo failed: {error}"), None);
        }
        if self.selected.as_ref().is_some_and(|selected| !self.knows_pass(selected)) {
            self.selected = Some(self.preset().output.clone());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::preset::parse_preset;

    fn preset(yaw: f32) -> Preset {
        let mut preset = parse_preset(
            r#"Preset(version: 1, name: "t", passes: [(name: "original", scene: "phong.wgsl")], output: "original")"#,
            std::path::Path::new("t.ron"),
        )
        .expect("parses");
        preset.scene.camera.yaw = yaw;
        preset
    }

    #[test]
    fn a_drag_is_one_step_and_redo_returns_to_where_undo_left() {
        let mut history = History::default();
        for yaw in [0.0, 1.0, 2.0] {
            history.record(&preset(yaw), Some("scene"));
        }
        history.close();
        history.record(&preset(3.0), Some("scene"));
        let undone = history.undo(&preset(4.0)).expect("a step");
        assert_eq!(undone.scene.camera.yaw, 3.0);
        let undone = history.undo(&undone).expect("the drag");
        assert_eq!(undone.scene.camera.yaw, 0.0, "the whole drag in one step");
        assert!(!history.can_undo());
        assert_eq!(history.redo(&undone).expect("redo").scene.camera.yaw, 3.0);
        assert_eq!(history.redo(&preset(3.0)).expect("redo").scene.camera.yaw, 4.0);
        assert!(!history.can_redo());
    }

    #[test]
    fn a_new_change_forgets_what_was_undone() {
        let mut history = History::default();
        history.record(&preset(0.0), None);
        history.undo(&preset(1.0));
        history.record(&preset(0.0), None);
        assert!(!history.can_redo());
    }
}
