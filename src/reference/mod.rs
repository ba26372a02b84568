//! f64 versions of every built-in pass, evaluated on the CPU from the same
//! inputs the GPU gets, to measure how far the GPU's output is from exact.
