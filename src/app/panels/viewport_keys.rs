//! The keys the viewport hands to a preset's keyboard passes. A click on
//! the picture of a preset that has one gives the picture the keyboard:
//! from then each key going down or up is the shader's (its JavaScript
//! keyCode through `job::named_key_code`, Shift, Control and Alt from the
//! modifiers), the arrows and Tab included, and the editor's plain-key
//! shortcuts wait; the command-key ones still work. Escape or a click
//! elsewhere gives the keyboard back, and every key still down goes up.

use crate::graph::{KEY_CODES, Renderer};
use crate::job::named_key_code;

/// Whether a modifier key is held, as egui's modifier state says.
type ModifierHeld = fn(&egui::Modifiers) -> bool;

/// The modifier keys egui reports as state, not as key events, and their keyCodes.
const MODIFIER_CODES: [(ModifierHeld, u8); 3] = [(|m| m.shift, 16), (|m| m.ctrl, 17), (|m| m.alt, 18)];

/// Which widget holds the keys, and the modifiers it last saw.
#[derive(Default)]
pub struct ViewportKeys {
    /// The picture's id while it has the keyboard.
    holder: Option<egui::Id>,
    modifiers: egui::Modifiers,
}

impl ViewportKeys {
    /// True while the picture has the keyboard: the editor's plain-key
    /// shortcuts then leave the keys to the shader.
    pub fn held(&self, ctx: &egui::Context) -> bool {
        self.holder.is_some_and(|id| ctx.memory(|memory| memory.has_focus(id)))
    }

    /// Passes this frame's keys on to `renderer` while `picture` has the
    /// keyboard, a click on it taking the keyboard where the preset has a
    /// keyboard pass (`takes_keys`).
    pub fn follow(&mut self, ui: &egui::Ui, picture: &egui::Response, takes_keys: bool, renderer: &mut Renderer) {
        if takes_keys && picture.clicked() {
            picture.request_focus();
        }
        let focused = takes_keys && picture.has_focus();
        if !focused {
            if self.holder.take().is_some() {
                release_all(renderer);
            }
            return;
        }
        if self.holder.is_none() {
            self.modifiers = egui::Modifiers::NONE;
        }
        self.holder = Some(picture.id);
        ui.memory_mut(|memory| {
            memory.set_focus_lock_filter(
                picture.id,
                egui::EventFilter { tab: true, horizontal_arrows: true, vertical_arrows: true, escape: false },
            );
        });
        let (events, modifiers) = ui.input(|input| (input.events.clone(), input.modifiers));
        for event in events {
            if let egui::Event::Key { key, pressed, repeat: false, .. } = event {
                if key == egui::Key::Escape {
                    ui.memory_mut(|memory| memory.surrender_focus(picture.id));
                    continue;
                }
                if let Some(code) = named_key_code(key.name()) {
                    renderer.set_key(code, pressed);
                }
            }
        }
        for (held, code) in MODIFIER_CODES {
            if held(&modifiers) != held(&self.modifiers) {
                renderer.set_key(code, held(&modifiers));
            }
        }
        self.modifiers = modifiers;
    }
}

/// Every key still down goes up: the keyboard left the picture.
fn release_all(renderer: &mut Renderer) {
    for code in 0..KEY_CODES {
        let code = code as u8;
        if renderer.keys().is_down(code) {
            renderer.set_key(code, false);
        }
    }
}
