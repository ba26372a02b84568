//! Doing what the editor is asked (`command.rs`): every `EditorCommand`,
//! whoever sent it, is done here, by `run_commands`, so a key, a button and
//! a test's `send` take the same path. The frame calls it twice: after the
//! toolbar (the keys' and buttons' commands, and the last frame's answers to
//! questions, then show in this frame), and after the panels have drawn,
//! before the questions (a path asked for by a panel is asked this frame).

use std::path::PathBuf;

use super::clip_recording::ClipRecording;
use super::command::EditorCommand;
use super::editor::EditorApp;
use super::layout::Tab;
use super::path_chooser::PathPurpose;
use super::toolbar::{export_to, proceed_with, remember, request_open, save, save_to, write_pass};
use crate::job::Job;

/// How many rounds of commands one UI frame does: a command may send others
/// (Save without a file asks where), and those are done in the same frame,
/// but a chain that never ends is cut there.
const ROUNDS: usize = 8;

impl EditorApp {
    /// Sends `command`, to be done at the next point the editor does its commands.
    pub fn send(&mut self, command: EditorCommand) {
        self.workbench.commands.send(command);
    }

    /// Does every command sent so far, and those they send in turn; whether
    /// it did any (what they changed is then to be drawn).
    pub(super) fn run_commands(&mut self, ctx: &egui::Context) -> bool {
        let mut any = false;
        for _ in 0..ROUNDS {
            let commands = self.workbench.commands.take();
            if commands.is_empty() {
                return any;
            }
            any = true;
            for command in commands {
                self.execute(ctx, command);
            }
        }
        if !self.workbench.commands.is_empty() {
            log::warn!("the editor's commands kept sending others; the rest wait for the next frame");
            ctx.request_repaint();
        }
        any
    }

    /// Does `command` now.
    pub(crate) fn execute(&mut self, ctx: &egui::Context, command: EditorCommand) {
        match command {
            EditorCommand::Ask(purpose) => self.paths.ask(purpose, &mut self.workbench),
            EditorCommand::Chosen { purpose, path } => self.on_path_chosen(ctx, purpose, path),
            EditorCommand::Open(path) => request_open(&mut self.workbench, path),
            EditorCommand::Save => {
                if save(&mut self.workbench).is_none() {
                    self.paths.ask(PathPurpose::SavePresetAs { then: None }, &mut self.workbench);
                }
            }
            EditorCommand::Undo => self.workbench.undo(),
            EditorCommand::Redo => self.workbench.redo(),
            EditorCommand::ReloadAll => self.workbench.reload_all(),
            EditorCommand::PlayPause => self.playing = !self.playing,
            EditorCommand::Step => self.step_frame(),
            EditorCommand::ResetFrames => self.reset_frames(),
            EditorCommand::SelectPlace(place) => {
                if let Some(pass) = self.workbench.preset().passes.get(place) {
                    self.workbench.selected = Some(pass.name.clone());
                }
            }
            EditorCommand::ToggleInspector => self.toggle_inspector(),
            EditorCommand::ToggleSplit => self.panels.inspector.toggle_split(),
            EditorCommand::ResetView => {
                let mut scene = self.workbench.preset().scene.clone();
                scene.camera = crate::scene::OrbitCamera::default();
                self.workbench.set_scene(scene);
                self.panels.inspector.zoom_pan = Default::default();
            }
            EditorCommand::ToggleHelp => self.help_open = !self.help_open,
            EditorCommand::ResetLayout => self.reset_layout(),
            EditorCommand::OpenFromShadertoy => self.from_shadertoy.open = true,
            EditorCommand::ShowSource { file, line } => {
                self.panels.code.show_source(&mut self.workbench, &file, line);
                self.show_tab(Tab::Code);
            }
            EditorCommand::DebugTexel { pass, texel } => {
                self.panels.debug.debug(&mut self.workbench, &pass, texel);
                self.show_tab(Tab::Debug);
            }
            EditorCommand::Close => self.close(ctx),
        }
    }

    /// Does what `path` was asked for.
    fn on_path_chosen(&mut self, ctx: &egui::Context, purpose: PathPurpose, path: PathBuf) {
        match purpose {
            PathPurpose::OpenPreset => {
                remember(&mut self.recent, path.clone());
                request_open(&mut self.workbench, path);
            }
            PathPurpose::SavePresetAs { then } => {
                if save_to(&mut self.workbench, &path)
                    && let Some(pending) = then
                    && proceed_with(&mut self.workbench, &pending)
                {
                    self.close(ctx);
                }
            }
            PathPurpose::ExportPreset => export_to(&mut self.workbench, &path),
            PathPurpose::ExportPass(pass) => write_pass(&mut self.workbench, &pass, &path),
            PathPurpose::ImportShadertoyFile => {
                self.paths.ask(PathPurpose::ImportInto { file: path }, &mut self.workbench);
            }
            PathPurpose::ImportInto { file } => {
                self.from_shadertoy.import_into(&file, &path, &mut self.workbench, &mut self.recent);
            }
            PathPurpose::CreatePastedIn => {
                self.from_shadertoy.create_in(&path, &mut self.workbench, &mut self.recent);
            }
            PathPurpose::RecordClip => {
                let job = Job { preset: self.workbench.preset().clone(), base_dir: self.workbench.base_dir.clone() };
                let (frames, fps) = (self.clips.frames, self.clips.fps);
                self.clips.recording = Some(ClipRecording::start(&self.workbench.gpu, job, path, frames, fps));
            }
            PathPurpose::ModelFile => {
                let mut scene = self.workbench.preset().scene.clone();
                scene.model = path.display().to_string();
                self.workbench.set_scene(scene);
            }
        }
    }
}
