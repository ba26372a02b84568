//! The editor's keyboard shortcuts, in one table that both decides what a
//! key does and lists it in the help overlay (F1), so the overlay cannot say
//! one thing while the key does another. The command key is the platform's
//! (Ctrl, or ⌘ on a Mac); a text field that has the keyboard keeps its keys.

use egui::{Key, KeyboardShortcut, Modifiers};

use super::command::EditorCommand;
use super::path_chooser::PathPurpose;

/// One line of the table.
#[derive(Clone, Debug)]
pub struct Shortcut {
    pub shortcut: KeyboardShortcut,
    pub command: EditorCommand,
    /// What the overlay says it does.
    pub does: &'static str,
}

const fn key(modifiers: Modifiers, key: Key, command: EditorCommand, does: &'static str) -> Shortcut {
    Shortcut { shortcut: KeyboardShortcut::new(modifiers, key), command, does }
}

const COMMAND: Modifiers = Modifiers::COMMAND;
const COMMAND_SHIFT: Modifiers = Modifiers::COMMAND.plus(Modifiers::SHIFT);
const NONE: Modifiers = Modifiers::NONE;

/// Every shortcut but the pass numbers, the most specific first (Ctrl+Shift+Z
/// before Ctrl+Z), as the overlay lists them.
pub const SHORTCUTS: [Shortcut; 14] = [
    key(COMMAND, Key::O, EditorCommand::Ask(PathPurpose::OpenPreset), "open a preset"),
    key(COMMAND_SHIFT, Key::S, EditorCommand::Ask(PathPurpose::SavePresetAs { then: None }), "save as"),
    key(COMMAND, Key::S, EditorCommand::Save, "save"),
    key(COMMAND, Key::E, EditorCommand::Ask(PathPurpose::ExportPreset), "export to a folder"),
    key(COMMAND_SHIFT, Key::Z, EditorCommand::Redo, "redo"),
    key(COMMAND, Key::Y, EditorCommand::Redo, "redo"),
    key(COMMAND, Key::Z, EditorCommand::Undo, "undo"),
    key(NONE, Key::F5, EditorCommand::ReloadAll, "reload every shader from disk"),
    key(NONE, Key::Space, EditorCommand::PlayPause, "play or pause time"),
    key(NONE, Key::I, EditorCommand::ToggleInspector, "switch between viewport and inspector"),
    key(NONE, Key::B, EditorCommand::ToggleSplit, "A/B split on or off"),
    key(NONE, Key::Home, EditorCommand::ResetView, "reset the camera and the inspector's zoom"),
    key(NONE, Key::F1, EditorCommand::ToggleHelp, "this list"),
    key(NONE, Key::Escape, EditorCommand::ToggleHelp, "close this list (while it is open)"),
];

/// The number keys, 1 to 9, that select a pass by its place.
const NUMBERS: [Key; 9] =
    [Key::Num1, Key::Num2, Key::Num3, Key::Num4, Key::Num5, Key::Num6, Key::Num7, Key::Num8, Key::Num9];

/// The commands pressed this frame, taken out of the input so nothing else
/// sees them; none while a text field has the keyboard, and only those with
/// the command key while the viewport hands the keys to a keyboard pass
/// (`viewport_holds_keys`). Escape counts only while the overlay is open.
pub fn pressed(ctx: &egui::Context, help_open: bool, viewport_holds_keys: bool) -> Vec<EditorCommand> {
    if ctx.egui_wants_keyboard_input() && !viewport_holds_keys {
        return Vec::new();
    }
    ctx.input_mut(|input| {
        let mut commands: Vec<EditorCommand> = SHORTCUTS
            .iter()
            .filter(|entry| help_open || entry.shortcut.logical_key != Key::Escape)
            .filter(|entry| !viewport_holds_keys || entry.shortcut.modifiers.command)
            .filter(|entry| input.consume_shortcut(&entry.shortcut))
            .map(|entry| entry.command.clone())
            .collect();
        if viewport_holds_keys {
            return commands;
        }
        for (place, number) in NUMBERS.iter().enumerate() {
            if input.consume_shortcut(&KeyboardShortcut::new(NONE, *number)) {
                commands.push(EditorCommand::SelectPlace(place));
            }
        }
        commands
    })
}

/// The help overlay: every shortcut and what it does.
pub(crate) fn help_overlay(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new("Keyboard shortcuts").open(open).collapsible(false).resizable(false).show(ctx, |ui| {
        egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
            for entry in &SHORTCUTS {
                ui.monospace(ctx.format_shortcut(&entry.shortcut));
                ui.label(entry.does);
                ui.end_row();
            }
            ui.monospace("1 … 9");
            ui.label("select the pass at that place in the list");
            ui.end_row();
        });
    });
}
