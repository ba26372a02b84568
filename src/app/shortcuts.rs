//! The editor's keyboard shortcuts, in one table that both decides what a
//! key does and lists it in the help overlay (F1), so the overlay cannot say
//! one thing while the key does another. The command key is the platform's
//! (Ctrl, or ⌘ on a Mac); a text field that has the keyboard keeps its keys.

use egui::{Key, KeyboardShortcut, Modifiers};

/// What a shortcut asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    Open,
    Save,
    SaveAs,
    Export,
    Undo,
    Redo,
    ReloadAll,
    PlayPause,
    /// Select the pass at this place in the list (0 = the first).
    SelectPass(usize),
    ToggleInspector,
    ToggleSplit,
    ResetView,
    Help,
}

/// One line of the table.
#[derive(Clone, Copy, Debug)]
pub struct Shortcut {
    pub shortcut: KeyboardShortcut,
    pub command: Command,
    /// What the overlay says it does.
    pub does: &'static str,
}

const fn key(modifiers: Modifiers, key: Key, command: Command, does: &'static str) -> Shortcut {
    Shortcut { shortcut: KeyboardShortcut::new(modifiers, key), command, does }
}

const COMMAND: Modifiers = Modifiers::COMMAND;
const COMMAND_SHIFT: Modifiers = Modifiers::COMMAND.plus(Modifiers::SHIFT);
const NONE: Modifiers = Modifiers::NONE;

/// Every shortcut but the pass numbers, the most specific first (Ctrl+Shift+Z
/// before Ctrl+Z), as the overlay lists them.
pub const SHORTCUTS: [Shortcut; 14] = [
    key(COMMAND, Key::O, Command::Open, "open a preset"),
    key(COMMAND_SHIFT, Key::S, Command::SaveAs, "save as"),
    key(COMMAND, Key::S, Command::Save, "save"),
    key(COMMAND, Key::E, Command::Export, "export to a folder"),
    key(COMMAND_SHIFT, Key::Z, Command::Redo, "redo"),
    key(COMMAND, Key::Y, Command::Redo, "redo"),
    key(COMMAND, Key::Z, Command::Undo, "undo"),
    key(NONE, Key::F5, Command::ReloadAll, "reload every shader from disk"),
    key(NONE, Key::Space, Command::PlayPause, "play or pause time"),
    key(NONE, Key::I, Command::ToggleInspector, "switch between viewport and inspector"),
    key(NONE, Key::B, Command::ToggleSplit, "A/B split on or off"),
    key(NONE, Key::Home, Command::ResetView, "reset the camera and the inspector's zoom"),
    key(NONE, Key::F1, Command::Help, "this list"),
    key(NONE, Key::Escape, Command::Help, "close this list (while it is open)"),
];

/// The number keys, 1 to 9, that select a pass by its place.
const NUMBERS: [Key; 9] =
    [Key::Num1, Key::Num2, Key::Num3, Key::Num4, Key::Num5, Key::Num6, Key::Num7, Key::Num8, Key::Num9];

/// The commands pressed this frame, taken out of the input so nothing else
/// sees them; none while a text field has the keyboard. Escape counts only
/// while the overlay is open.
pub fn pressed(ctx: &egui::Context, help_open: bool) -> Vec<Command> {
    if ctx.egui_wants_keyboard_input() {
        return Vec::new();
    }
    ctx.input_mut(|input| {
        let mut commands: Vec<Command> = SHORTCUTS
            .iter()
            .filter(|entry| help_open || entry.shortcut.logical_key != Key::Escape)
            .filter(|entry| input.consume_shortcut(&entry.shortcut))
            .map(|entry| entry.command)
            .collect();
        for (place, number) in NUMBERS.iter().enumerate() {
            if input.consume_shortcut(&KeyboardShortcut::new(NONE, *number)) {
                commands.push(Command::SelectPass(place));
            }
        }
        commands
    })
}

/// The help overlay: every shortcut and what it does.
pub fn help_overlay(ctx: &egui::Context, open: &mut bool) {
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
