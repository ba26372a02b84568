//! The editor's one way of being asked to do something. Every key (the
//! shortcut table), toolbar button, menu item, dialog answer and panel
//! request (a log line's "show", the inspector's "Debug this pixel") is an
//! `EditorCommand` sent to the workbench's queue; `EditorApp::execute`
//! (`execute.rs`) does each, at one point of the UI frame. A test (or a
//! script) sends any command as a click would, without a window.
//!
//! Edits of the document itself — a parameter dragged, a pass renamed — are
//! the workbench's methods, called by the panels that show what they change;
//! a command is what the editor around the document does: files, time,
//! panels, questions.

use std::path::PathBuf;

use super::path_chooser::PathPurpose;

/// Something the editor is asked to do.
#[derive(Clone, Debug, PartialEq)]
pub enum EditorCommand {
    /// Ask for a path (the desktop's dialog, or the path field), then do
    /// what it is for (`Chosen`).
    Ask(PathPurpose),
    /// A path was chosen for `purpose`: do what it was asked for.
    Chosen {
        purpose: PathPurpose,
        path: PathBuf,
    },
    /// Open the preset at this path, asking first about unsaved changes (the Recent menu).
    Open(PathBuf),
    /// Save to the preset's file, or ask where if it has none yet.
    Save,
    Undo,
    Redo,
    /// Rebuild every pass from its shader on disk (F5).
    ReloadAll,
    PlayPause,
    /// One more frame while paused: time + 1/60 s, the frame counter + 1.
    Step,
    /// Time and the frame counter to 0, feedback textures to zero.
    ResetFrames,
    /// Select the pass at this place in the list (0 = the first).
    SelectPlace(usize),
    /// Bring the inspector to the front, or back to the viewport.
    ToggleInspector,
    /// The inspector's A/B split on or off.
    ToggleSplit,
    /// The camera back to its default, the inspector's zoom and pan too.
    ResetView,
    /// The shortcuts' overlay open or closed (F1).
    ToggleHelp,
    /// The panels back where they first were.
    ResetLayout,
    /// Open the From Shadertoy window.
    OpenFromShadertoy,
    /// Show `file` at `line` in the code panel (a log line's "show").
    ShowSource {
        file: PathBuf,
        line: u32,
    },
    /// Interpret texel `texel` of pass `pass` in the debug panel.
    DebugTexel {
        pass: String,
        texel: (u32, u32),
    },
    /// Close the window: the unsaved changes' question is settled.
    Close,
}

/// The commands sent since the editor last did them, in the order sent.
#[derive(Debug, Default)]
pub struct CommandQueue {
    commands: Vec<EditorCommand>,
}

impl CommandQueue {
    /// Asks for `command`; the editor does it at its next point for commands.
    pub fn send(&mut self, command: EditorCommand) {
        self.commands.push(command);
    }

    /// Takes every command sent so far, oldest first.
    pub fn take(&mut self) -> Vec<EditorCommand> {
        std::mem::take(&mut self.commands)
    }

    /// Whether a command waits.
    pub fn is_empty(&self) -> bool {
        self.commands.is_empty()
    }
}
