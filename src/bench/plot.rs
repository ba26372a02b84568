//! The benchmark's picture: GPU time against relative RMS error of the bloom
//! term, both on log scales, one point per variant and size, drawn with the
//! image crate and text from egui's bundled Hack font.

use std::path::Path;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use image::{Rgba, RgbaImage};

use super::{BenchError, BenchRow};

const WIDTH: u32 = 960;
const HEIGHT: u32 = 640;
const MARGIN: (f64, f64, f64, f64) = (90.0, 30.0, 40.0, 70.0); // left, right, top, bottom
const PALETTE: [[u8; 3]; 8] = [
    [230, 80, 60],
    [60, 130, 230],
    [60, 170, 90],
    [200, 150, 40],
    [150, 80, 200],
    [40, 170, 180],
    [90, 90, 90],
    [220, 90, 170],
];

fn blend(image: &mut RgbaImage, x: i64, y: i64, colour: [u8; 3], coverage: f32) {
    if x < 0 || y < 0 || x >= i64::from(image.width()) || y >= i64::from(image.height()) {
        return;
    }
    let pixel = image.get_pixel_mut(x as u32, y as u32);
    for (value, target) in pixel.0.iter_mut().zip(colour) {
        let old = f32::from(*value);
        *value = (old + (f32::from(target) - old) * coverage.clamp(0.0, 1.0)).round() as u8;
    }
}

fn text(image: &mut RgbaImage, font: &FontRef, at: (f64, f64), size: f32, colour: [u8; 3], content: &str) {
    let scaled = font.as_scaled(PxScale::from(size));
    let mut caret = at.0 as f32;
    for character in content.chars() {
        let glyph = scaled.scaled_glyph(character);
        let advance = scaled.h_advance(glyph.id);
        let glyph = ab_glyph::Glyph { position: ab_glyph::point(caret, at.1 as f32), ..glyph };
        if let Some(outline) = font.outline_glyph(glyph) {
            let bounds = outline.px_bounds();
            outline.draw(|x, y, coverage| {
                blend(image, bounds.min.x as i64 + i64::from(x), bounds.min.y as i64 + i64::from(y), colour, coverage);
            });
        }
        caret += advance;
    }
}

fn line(image: &mut RgbaImage, from: (f64, f64), to: (f64, f64), colour: [u8; 3]) {
    let steps = (to.0 - from.0).abs().max((to.1 - from.1).abs()).ceil().max(1.0) as usize;
    for step in 0..=steps {
        let t = step as f64 / steps as f64;
        blend(
            image,
            (from.0 + (to.0 - from.0) * t).round() as i64,
            (from.1 + (to.1 - from.1) * t).round() as i64,
            colour,
            1.0,
        );
    }
}

fn disc(image: &mut RgbaImage, centre: (f64, f64), radius: f64, colour: [u8; 3]) {
    let r = radius.ceil() as i64;
    for dy in -r..=r {
        for dx in -r..=r {
            let distance = ((dx * dx + dy * dy) as f64).sqrt();
            blend(image, centre.0 as i64 + dx, centre.1 as i64 + dy, colour, (radius + 0.5 - distance) as f32);
        }
    }
}

/// Decades covering `low`…`high` (both positive).
fn decades(low: f64, high: f64) -> (i32, i32) {
    (low.log10().floor() as i32, high.log10().ceil().max(low.log10().floor() + 1.0) as i32)
}

/// Writes the log-log plot of `rows` to `path`.
pub fn write_plot(path: &Path, rows: &[BenchRow]) -> Result<(), BenchError> {
    let font = FontRef::try_from_slice(epaint_default_fonts::HACK_REGULAR)
        .map_err(|e| BenchError::Plot(format!("its font: {e}")))?;
    let mut image = RgbaImage::from_pixel(WIDTH, HEIGHT, Rgba([255, 255, 255, 255]));
    let points: Vec<&BenchRow> =
        rows.iter().filter(|r| r.ms > 0.0 && r.bloom.rel_rms > 0.0 && r.ms.is_finite()).collect();
    if points.is_empty() {
        return Err(BenchError::Plot("no point to plot (every time or error was zero or not finite)".to_string()));
    }
    let (x_low, x_high) =
        decades(points.iter().map(|r| r.ms).fold(f64::MAX, f64::min), points.iter().map(|r| r.ms).fold(0.0, f64::max));
    let (y_low, y_high) = decades(
        points.iter().map(|r| r.bloom.rel_rms).fold(f64::MAX, f64::min),
        points.iter().map(|r| r.bloom.rel_rms).fold(0.0, f64::max),
    );
    let (left, right, top, bottom) = MARGIN;
    let plot_width = f64::from(WIDTH) - left - right;
    let plot_height = f64::from(HEIGHT) - top - bottom;
    let to_x = |ms: f64| left + (ms.log10() - f64::from(x_low)) / f64::from(x_high - x_low) * plot_width;
    let to_y = |error: f64| top + (f64::from(y_high) - error.log10()) / f64::from(y_high - y_low) * plot_height;
    let (grey, black) = ([215, 215, 215], [30, 30, 30]);
    for decade in x_low..=x_high {
        let x = to_x(10f64.powi(decade));
        line(&mut image, (x, top), (x, top + plot_height), grey);
        text(&mut image, &font, (x - 16.0, top + plot_height + 20.0), 14.0, black, &format!("1e{decade}"));
    }
    for decade in y_low..=y_high {
        let y = to_y(10f64.powi(decade));
        line(&mut image, (left, y), (left + plot_width, y), grey);
        text(&mut image, &font, (left - 50.0, y + 5.0), 14.0, black, &format!("1e{decade}"));
    }
    line(&mut image, (left, top + plot_height), (left + plot_width, top + plot_height), black);
    line(&mut image, (left, top), (left, top + plot_height), black);
    text(
        &mut image,
        &font,
        (left + plot_width / 2.0 - 150.0, f64::from(HEIGHT) - 20.0),
        16.0,
        black,
        "post chain GPU time, ms (log)",
    );
    text(&mut image, &font, (8.0, 22.0), 16.0, black, "relative RMS error of the bloom term (log)");

    let mut variants: Vec<&str> = Vec::new();
    for row in &points {
        if !variants.contains(&row.variant.as_str()) {
            variants.push(&row.variant);
        }
    }
    for row in &points {
        let colour = PALETTE[variants.iter().position(|v| *v == row.variant).unwrap_or(0) % PALETTE.len()];
        let centre = (to_x(row.ms), to_y(row.bloom.rel_rms));
        disc(&mut image, centre, 5.0, colour);
        text(
            &mut image,
            &font,
            (centre.0 + 8.0, centre.1 - 6.0),
            12.0,
            black,
            &format!("{}×{}", row.size.0, row.size.1),
        );
    }
    for (index, variant) in variants.iter().enumerate() {
        let y = top + 20.0 + index as f64 * 20.0;
        disc(&mut image, (left + plot_width - 190.0, y - 4.0), 5.0, PALETTE[index % PALETTE.len()]);
        text(&mut image, &font, (left + plot_width - 178.0, y + 1.0), 14.0, black, variant);
    }
    let write_error = |reason: String| BenchError::Write { path: path.to_path_buf(), reason };
    let mut bytes = Vec::new();
    image
        .write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
        .map_err(|e| write_error(format!("cannot encode the plot: {e}")))?;
    crate::atomic_file::write_atomically(path, |file| std::io::Write::write_all(file, &bytes))
        .map_err(|e| write_error(format!("cannot write the plot: {e}")))
}
