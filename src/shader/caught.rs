//! naga's frontends and validator have panicked on some inputs (its GLSL
//! frontend most of all). Each call into them that can goes through
//! `catch_panic`: a panic becomes an error of the shader, the process goes
//! on, and the panic's message is not printed as a crash (a hook installed
//! once stays quiet for panics inside a catching call on that thread, and
//! passes every other panic on to the hook that was there before).

use std::cell::Cell;
use std::sync::Once;

thread_local! {
    static CATCHING: Cell<bool> = const { Cell::new(false) };
}

static QUIET_HOOK: Once = Once::new();

/// Runs `work`; a panic inside it comes back as its message.
pub(crate) fn catch_panic<T>(work: impl FnOnce() -> T) -> Result<T, String> {
    QUIET_HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !CATCHING.with(Cell::get) {
                previous(info);
            }
        }));
    });
    let was = CATCHING.with(|catching| catching.replace(true));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(work));
    CATCHING.with(|catching| catching.set(was));
    result.map_err(|panic| {
        panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "no message".to_string())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_comes_back_as_its_message_and_a_value_as_itself() {
        assert_eq!(catch_panic(|| 3), Ok(3));
        let caught = catch_panic(|| -> u32 { panic!("naga gave up at {}", 7) });
        assert_eq!(caught, Err("naga gave up at 7".to_string()));
        assert!(!CATCHING.with(Cell::get), "the thread is no longer catching");
    }
}
