//! `--keys`: key presses for the keyboard passes of a render or a clip,
//! written `t=SECONDS:down|up:KEY`, separated by commas or lines (a file of
//! them, `#` starting a comment), KEY a JavaScript keyCode (a number, 0–255,
//! as the site's keyboard texture has its columns) or a key's name (`Space`,
//! `Left`, `A`, `Num7`, `F5`: egui's names, which the editor's keys go
//! through too, `named_key_code`). An event at time t is seen by the first frame at t or
//! later; the frames before the last one that a render does not draw still
//! take their events, so a key's press and toggle are the same whether or
//! not they are drawn.

use std::path::Path;

use crate::graph::Renderer;

/// The most a script file may hold: far more presses than any clip needs,
/// and a bound before the text is read.
const MAX_SCRIPT_BYTES: u64 = 1 << 20;

/// One key going down or up at a time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeyEvent {
    pub time: f32,
    pub code: u8,
    pub down: bool,
}

/// A script's events, in time order (events at one time in the script's order).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct KeyScript {
    events: Vec<KeyEvent>,
}

impl KeyScript {
    /// `--keys ARGUMENT`: the file it names where there is one, else the script itself.
    pub fn from_argument(argument: &str) -> Result<Self, String> {
        let path = Path::new(argument);
        if !path.is_file() {
            return Self::parse(argument).map_err(|(_, error)| error);
        }
        let size = std::fs::metadata(path).map_err(|error| format!("{}: {error}", path.display()))?.len();
        if size > MAX_SCRIPT_BYTES {
            return Err(format!("{}: {size} bytes, past the {MAX_SCRIPT_BYTES} a key script may hold", path.display()));
        }
        let text = std::fs::read_to_string(path).map_err(|error| format!("{}: {error}", path.display()))?;
        Self::parse(&text).map_err(|(line, error)| format!("{}:{line}: {error}", path.display()))
    }

    /// Parses a script; an error gives its line (1-based) and what is wrong.
    pub fn parse(text: &str) -> Result<Self, (usize, String)> {
        let mut events = Vec::new();
        for (line, content) in text.lines().enumerate() {
            let content = content.split('#').next().unwrap_or("");
            for item in content.split(',').map(str::trim).filter(|item| !item.is_empty()) {
                events.push(parse_event(item).map_err(|error| (line + 1, format!("{item:?}: {error}")))?);
            }
        }
        events.sort_by(|a, b| a.time.total_cmp(&b.time));
        Ok(Self { events })
    }

    /// The events, in time order.
    pub fn events(&self) -> &[KeyEvent] {
        &self.events
    }

    /// A cursor over the script for one run of frames.
    pub(crate) fn player(&self) -> KeyPlayer<'_> {
        KeyPlayer { events: &self.events, next: 0 }
    }
}

fn parse_event(item: &str) -> Result<KeyEvent, String> {
    let expected = "expected t=SECONDS:down|up:KEY, for example t=0.5:down:32";
    let mut parts = item.split(':').map(str::trim);
    let (Some(time), Some(action), Some(key), None) = (parts.next(), parts.next(), parts.next(), parts.next()) else {
        return Err(expected.to_string());
    };
    let time = time
        .strip_prefix("t=")
        .and_then(|seconds| seconds.trim().parse::<f32>().ok())
        .filter(|seconds| seconds.is_finite())
        .ok_or_else(|| format!("the time {time:?} is not t=SECONDS; {expected}"))?;
    let down = match action.to_ascii_lowercase().as_str() {
        "down" => true,
        "up" => false,
        _ => return Err(format!("{action:?} is neither down nor up")),
    };
    let code = key_code(key).ok_or_else(|| {
        format!("{key:?} is not a keyCode from 0 to 255 nor a key's name (Space, Left, A, Num7, F5, …)")
    })?;
    Ok(KeyEvent { time, code, down })
}

/// The JavaScript keyCode `key` gives: a number from 0 to 255 is one,
/// anything else a key's name (`named_key_code`).
pub fn key_code(key: &str) -> Option<u8> {
    key.parse::<u8>().ok().or_else(|| named_key_code(key))
}

/// The JavaScript keyCode of the key named `name` as egui spells it (any
/// case): `A`–`Z`, a digit `0`–`9` (or `Num0`–`Num9`), `F1`–`F24`, `Space`,
/// `Left`, `Enter`, `Shift`, … (`NAMED_KEYS`).
pub fn named_key_code(name: &str) -> Option<u8> {
    let upper = name.to_ascii_uppercase();
    let digit = upper.strip_prefix("NUM").unwrap_or(&upper);
    if let [number @ b'0'..=b'9'] = digit.as_bytes() {
        return Some(*number);
    }
    if let [letter @ b'A'..=b'Z'] = upper.as_bytes() {
        return Some(*letter);
    }
    if let Some(number) = upper.strip_prefix('F').and_then(|n| n.parse::<u8>().ok()).filter(|n| (1..=24).contains(n)) {
        return Some(111 + number);
    }
    NAMED_KEYS.iter().find(|(known, _)| known.eq_ignore_ascii_case(name)).map(|&(_, code)| code)
}

/// The keys with a name and no letter or number of their own, and their
/// keyCodes (the DOM's legacy `keyCode` table, as browsers give it on a US layout).
const NAMED_KEYS: &[(&str, u8)] = &[
    ("Backspace", 8),
    ("Tab", 9),
    ("Enter", 13),
    ("Shift", 16),
    ("Control", 17),
    ("Alt", 18),
    ("Escape", 27),
    ("Space", 32),
    ("PageUp", 33),
    ("PageDown", 34),
    ("End", 35),
    ("Home", 36),
    ("Left", 37),
    ("Up", 38),
    ("Right", 39),
    ("Down", 40),
    ("Insert", 45),
    ("Delete", 46),
    ("Semicolon", 186),
    ("Equals", 187),
    ("Comma", 188),
    ("Minus", 189),
    ("Period", 190),
    ("Slash", 191),
    ("Backtick", 192),
    ("OpenBracket", 219),
    ("Backslash", 220),
    ("CloseBracket", 221),
    ("Quote", 222),
];

/// Where a run of frames has got in a script.
pub(crate) struct KeyPlayer<'a> {
    events: &'a [KeyEvent],
    next: usize,
}

impl KeyPlayer<'_> {
    /// Plays the events before the first frame, at `time`, of frames `step`
    /// apart: those up to the frame before it went down in earlier frames,
    /// those after it in the first one.
    pub fn play_first(&mut self, renderer: &mut Renderer, time: f32, step: f32) {
        self.play_until(renderer, time - step);
        renderer.keys_pressed_before();
        self.play_until(renderer, time);
    }

    /// Presses and releases on `renderer` every key event up to `time` not yet played.
    pub fn play_until(&mut self, renderer: &mut Renderer, time: f32) {
        while let Some(event) = self.events.get(self.next).filter(|event| event.time <= time) {
            renderer.set_key(event.code, event.down);
            self.next += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_script_is_events_in_time_order_by_code_or_name() {
        let script = KeyScript::parse("t=0.7:up:32, t=0.5:down:Space\n# a comment\nt=1:down:a,t=2:Down:left,t=3:up:F1")
            .expect("parses");
        let codes: Vec<(f32, u8, bool)> = script.events().iter().map(|e| (e.time, e.code, e.down)).collect();
        assert_eq!(codes, [(0.5, 32, true), (0.7, 32, false), (1.0, 65, true), (2.0, 37, true), (3.0, 112, false)]);
        assert_eq!(key_code("7"), Some(7), "a number is a keyCode");
        assert_eq!(named_key_code("7"), Some(55), "a name is a key");
        assert_eq!(key_code("Num7"), Some(55));
        assert_eq!(key_code("255"), Some(255));
        assert_eq!(key_code("256"), None);
    }

    #[test]
    fn a_wrong_event_names_its_line_and_what_is_wrong() {
        let (line, error) = KeyScript::parse("t=0.5:down:32\nt=x:down:32").expect_err("refused");
        assert_eq!(line, 2);
        assert!(error.contains("t=SECONDS"), "{error}");
        let (_, error) = KeyScript::parse("t=1:held:32").expect_err("refused");
        assert!(error.contains("neither down nor up"), "{error}");
        let (_, error) = KeyScript::parse("t=1:down:Hyper").expect_err("refused");
        assert!(error.contains("keyCode"), "{error}");
        assert!(KeyScript::parse("t=inf:down:32").is_err());
    }
}
