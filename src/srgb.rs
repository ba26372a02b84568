//! The sRGB transfer function, both ways: how PNGs, the display and the
//! site's canvas hold colour (8-bit codes of the encoded value), against
//! the linear values shaderlab's textures hold. Its own floor-0 room so that
//! a readback of an sRGB texture and an image file decode alike.

/// The sRGB transfer function, linear → encoded, for values in 0…1.
pub fn linear_to_srgb(linear: f32) -> f32 {
    if linear <= 0.003_130_8 { 12.92 * linear } else { 1.055 * linear.powf(1.0 / 2.4) - 0.055 }
}

/// The sRGB transfer function, encoded → linear.
pub fn srgb_to_linear(encoded: f32) -> f32 {
    if encoded <= 0.040_45 { encoded / 12.92 } else { ((encoded + 0.055) / 1.055).powf(2.4) }
}

/// The linear value of each 8-bit sRGB code, as a sampler of an sRGB
/// texture returns it.
pub fn decoded_codes() -> &'static [f32; 256] {
    static DECODED: std::sync::OnceLock<[f32; 256]> = std::sync::OnceLock::new();
    DECODED.get_or_init(|| std::array::from_fn(|code| srgb_to_linear(code as f32 / 255.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transfer_functions_invert_each_other() {
        for i in 0..=100 {
            let x = i as f32 / 100.0;
            assert!((srgb_to_linear(linear_to_srgb(x)) - x).abs() < 1e-5);
        }
    }

    #[test]
    fn every_code_decodes_and_encodes_back_to_itself() {
        for (code, &linear) in decoded_codes().iter().enumerate() {
            assert_eq!((linear_to_srgb(linear) * 255.0).round() as usize, code);
        }
    }
}
