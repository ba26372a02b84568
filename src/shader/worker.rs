//! The thread a shader's text is read on. naga's parsers, its validator and
//! shaderlab's interpreter recurse over a shader's nesting, and a stack
//! overflow is no panic: it aborts the process, the editor with it.
//! `limits.rs` bounds the nesting before naga reads the text; the work also
//! runs on a thread of its own with a stack far larger than the main
//! thread's (the memory is reserved, not used, until a deep shader needs
//! it), so what the limits let through has room, and a panic there comes
//! back as an error.

use super::caught::catch_panic;

/// The stack of the thread that reads shaders.
pub(crate) const STACK_BYTES: usize = 256 << 20;

/// A builder of threads with a `STACK_BYTES` stack, for work that walks a
/// shader's nesting on threads of its own (the whole-pass reference's rows).
pub fn deep_stack_thread(name: &str) -> std::thread::Builder {
    std::thread::Builder::new().name(name.to_string()).stack_size(STACK_BYTES)
}

/// Runs `work` on a thread with a `STACK_BYTES` stack and waits for it; a
/// panic inside it, or a thread that could not start, comes back as a message.
pub fn on_deep_stack<T: Send>(work: impl FnOnce() -> T + Send) -> Result<T, String> {
    std::thread::scope(|scope| {
        let thread = deep_stack_thread("shader text")
            .spawn_scoped(scope, || catch_panic(work))
            .map_err(|error| format!("could not start the thread that reads shaders: {error}"))?;
        thread.join().unwrap_or_else(|_| Err("the thread that reads shaders stopped".to_string()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn depth(n: u64) -> u64 {
        let frame = std::hint::black_box([n; 64]);
        if n == 0 { 0 } else { 1 + depth(frame[0] - 1) }
    }

    #[test]
    fn deep_recursion_has_room_and_a_panic_comes_back() {
        // About 50 MB of stack: several times what the main thread has.
        assert_eq!(on_deep_stack(|| depth(100_000)), Ok(100_000));
        let caught = on_deep_stack(|| -> u32 { panic!("inside") });
        assert_eq!(caught, Err("inside".to_string()));
    }
}
