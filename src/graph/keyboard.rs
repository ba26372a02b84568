//! The keyboard input, as Shadertoy gives it to a shader: a texture of 256
//! columns, one per JavaScript keyCode, and three rows — 0: the key is down;
//! 1: it went down this frame; 2: it has been pressed an odd number of
//! times (a toggle). A texel reads (1, 0, 0, 1) where its fact holds and
//! (0, 0, 0, 1) where it does not: the site's one-channel 8-bit texture,
//! sampled. The site's rows count up from v = 0, the bottom, as GL's do;
//! shaderlab's textures are stored top row first and a Shadertoy pass's
//! reads turned over, so the texture holds the site's row 0 as its last
//! row: a WGSL pass reads "down" at `textureLoad(keys, vec2(code, 2), 0)`.
//! The renderer keeps one `Keyboard` for every keyboard pass; the editor and
//! `--keys` only press and release keys on it.

use crate::gpu::TextureData;

/// Columns: the keyCodes a key can have.
pub const KEY_CODES: usize = 256;
/// Rows: down, pressed this frame, toggled.
pub const KEYBOARD_ROWS: usize = 3;

/// What each key is doing, as the keyboard texture shows it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Keyboard {
    down: [bool; KEY_CODES],
    pressed: [bool; KEY_CODES],
    toggled: [bool; KEY_CODES],
}

impl Default for Keyboard {
    fn default() -> Self {
        Self { down: [false; KEY_CODES], pressed: [false; KEY_CODES], toggled: [false; KEY_CODES] }
    }
}

impl Keyboard {
    /// Key `code` went down (`down`) or up. A key that is already down and
    /// goes down again (the system's repeat) is no new press. Returns true
    /// when the texture changes.
    pub fn set(&mut self, code: u8, down: bool) -> bool {
        let key = usize::from(code);
        if self.down[key] == down {
            return false;
        }
        self.down[key] = down;
        if down {
            self.pressed[key] = true;
            self.toggled[key] = !self.toggled[key];
        }
        true
    }

    /// The frame ended: no key went down in the next one yet. Returns true
    /// when the texture changes.
    pub fn next_frame(&mut self) -> bool {
        let any = self.pressed.contains(&true);
        self.pressed = [false; KEY_CODES];
        any
    }

    /// Whether key `code` is down.
    pub fn is_down(&self, code: u8) -> bool {
        self.down[usize::from(code)]
    }

    /// The texels of the texture, its top row first: toggled, pressed, down
    /// (the site's rows 2, 1, 0).
    pub fn texels(&self) -> TextureData {
        let mut texels = Vec::with_capacity(KEY_CODES * KEYBOARD_ROWS);
        for row in [&self.toggled, &self.pressed, &self.down] {
            texels.extend(row.iter().map(|&on| [f32::from(u8::from(on)), 0.0, 0.0, 1.0]));
        }
        TextureData { width: KEY_CODES as u32, height: KEYBOARD_ROWS as u32, texels }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The site's row `row` (0 down, 1 pressed, 2 toggled) of key `code`.
    fn texel(keyboard: &Keyboard, code: usize, row: usize) -> f32 {
        keyboard.texels().texels[(KEYBOARD_ROWS - 1 - row) * KEY_CODES + code][0]
    }

    #[test]
    fn a_press_is_down_pressed_for_its_frame_and_toggles() {
        let mut keyboard = Keyboard::default();
        assert!(keyboard.set(32, true));
        assert_eq!([texel(&keyboard, 32, 0), texel(&keyboard, 32, 1), texel(&keyboard, 32, 2)], [1.0, 1.0, 1.0]);
        assert!(!keyboard.set(32, true), "a repeat is no new press");
        assert!(keyboard.next_frame());
        assert_eq!([texel(&keyboard, 32, 0), texel(&keyboard, 32, 1), texel(&keyboard, 32, 2)], [1.0, 0.0, 1.0]);
        assert!(keyboard.set(32, false));
        assert_eq!([texel(&keyboard, 32, 0), texel(&keyboard, 32, 2)], [0.0, 1.0]);
        keyboard.set(32, true);
        keyboard.set(32, false);
        assert_eq!(texel(&keyboard, 32, 2), 0.0, "a second press toggles back");
        assert_eq!(texel(&keyboard, 33, 0), 0.0);
        assert!(keyboard.texels().texels.iter().all(|texel| texel[3] == 1.0));
    }
}
