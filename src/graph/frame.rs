//! The engine's `Frame` uniform at `@group(0) @binding(0)`: camera, light,
//! material, target size and time, filled from the preset's scene. Its WGSL
//! twin is `struct Frame` in shaders/lib/frame.wgsl, which shaders import;
//! a test keeps the two the same member by member.

use glam::{Mat3, Mat4, Vec4};

use super::Keyboard;
use crate::preset::SceneSettings;

/// The `Frame` uniform, laid out as WGSL lays out `struct Frame`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct FrameUniform {
    pub view: [[f32; 4]; 4],
    pub projection: [[f32; 4]; 4],
    pub model: [[f32; 4]; 4],
    /// Inverse transpose of the model matrix's upper 3×3, in a mat4.
    pub normal_matrix: [[f32; 4]; 4],
    /// World space, w = 1.
    pub camera_position: [f32; 4],
    /// Unit vector towards the light (zero for none), w = 0.
    pub light_direction: [f32; 4],
    pub light_ambient: [f32; 4],
    pub light_diffuse: [f32; 4],
    pub light_specular: [f32; 4],
    pub material_ambient: [f32; 4],
    pub material_diffuse: [f32; 4],
    pub material_specular: [f32; 4],
    /// This pass's target size in pixels.
    pub resolution: [f32; 2],
    /// The preset's output size in pixels (σ and widths are given in these).
    pub output_resolution: [f32; 2],
    /// Seconds since the editor started; 0 on the command line.
    pub time: f32,
    pub shininess: f32,
    /// Frames since the start or the last reset (0 on the first).
    pub frame_index: u32,
    pub padding: u32,
    /// The pointer over the viewport while its button is down, in output
    /// pixels (y down), z = 1 while down.
    pub pointer: [f32; 4],
    /// Seconds from the frame before to this one (Shadertoy's iTimeDelta).
    pub time_delta: f32,
    /// Frames a second the animation runs at (iFrameRate).
    pub frame_rate: f32,
    pub padding_2: [u32; 2],
    /// Year, month − 1, day, seconds of the day (UTC; iDate).
    pub date: [f32; 4],
    /// Where the pointer's button last went down, in output pixels (y
    /// down); z = 1 on the frame it went down, w = 1 once it has (iMouse.zw).
    pub click: [f32; 4],
    /// Each of the pass's first four inputs' media time in seconds: an
    /// audio pass's place in its track, else 0 (iChannelTime).
    pub channel_time: [f32; 4],
    /// Samples a second of the sound the pass hears: its first audio
    /// input's rate, else `SOUND_RATE`, a Sound pass's always (iSampleRate).
    pub sample_rate: f32,
    pub padding_3: [u32; 3],
}

/// The rate a Sound pass's samples are rendered at, and what a pass without
/// an audio input hears as `iSampleRate`: the site's.
pub const SOUND_RATE: f32 = 44_100.0;

/// What changes from frame to frame: in the `Frame` uniform the clock, the
/// frame counter, the pointer and the date; in the keyboard passes' texture
/// the keys.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Moment {
    /// Seconds since the start.
    pub time: f32,
    /// Seconds since the frame before.
    pub time_delta: f32,
    /// Frames since the start or the last reset (0 on the first).
    pub frame_index: u32,
    /// As `FrameUniform::pointer`.
    pub pointer: [f32; 4],
    /// As `FrameUniform::click`.
    pub click: [f32; 4],
    /// As `FrameUniform::date`.
    pub date: [f32; 4],
    /// What the keyboard passes show.
    pub keys: Keyboard,
}

impl Moment {
    /// The pointer moved to `pointer`: a press (z from 0 to 1) is a click
    /// there, flagged for the frame it happens in; any other move clears the flag.
    pub fn point(&mut self, pointer: [f32; 4]) {
        let pressed = pointer[2] > 0.5 && self.pointer[2] <= 0.5;
        self.click = if pressed {
            [pointer[0], pointer[1], 1.0, 1.0]
        } else {
            [self.click[0], self.click[1], 0.0, self.click[3]]
        };
        self.pointer = pointer;
    }
}

/// Year, month − 1, day and seconds of the day (UTC) of `seconds` since the
/// Unix epoch, as Shadertoy's iDate gives them (the civil-from-days
/// algorithm of Howard Hinnant's date library).
pub fn shadertoy_date(seconds: f64) -> [f32; 4] {
    let days = (seconds / 86_400.0).floor() as i64;
    let of_day = seconds - days as f64 * 86_400.0;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let day_of_era = z - era * 146_097;
    let year_of_era = (day_of_era - day_of_era / 1460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let shifted_month = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * shifted_month + 2) / 5 + 1;
    let month = if shifted_month < 10 { shifted_month + 3 } else { shifted_month - 9 };
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    [year as f32, (month - 1) as f32, day as f32, of_day as f32]
}

/// The date now, as `shadertoy_date` gives it.
pub fn date_now() -> [f32; 4] {
    let since = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
    shadertoy_date(since.as_secs_f64())
}

/// Bytes of the `Frame` uniform.
pub const FRAME_UNIFORM_SIZE: u32 = std::mem::size_of::<FrameUniform>() as u32;

fn colour(rgb: [f32; 3]) -> [f32; 4] {
    [rgb[0], rgb[1], rgb[2], 1.0]
}

impl FrameUniform {
    /// The uniform for a pass of `target` size in a frame of `output` size.
    pub fn new(scene: &SceneSettings, target: (u32, u32), output: (u32, u32), time: f32) -> Self {
        let camera = &scene.camera;
        let aspect = output.0 as f32 / output.1 as f32;
        let model = Mat4::IDENTITY;
        let normal_matrix = Mat4::from_mat3(Mat3::from_mat4(model).inverse().transpose());
        let light = scene.light.unit_direction();
        Self {
            view: camera.view().to_cols_array_2d(),
            projection: camera.projection(aspect).to_cols_array_2d(),
            model: model.to_cols_array_2d(),
            normal_matrix: normal_matrix.to_cols_array_2d(),
            camera_position: camera.eye().extend(1.0).to_array(),
            light_direction: Vec4::new(light.x, light.y, light.z, 0.0).to_array(),
            light_ambient: colour(scene.light.ambient),
            light_diffuse: colour(scene.light.diffuse),
            light_specular: colour(scene.light.specular),
            material_ambient: colour(scene.material.ambient),
            material_diffuse: colour(scene.material.diffuse),
            material_specular: colour(scene.material.specular),
            resolution: [target.0 as f32, target.1 as f32],
            output_resolution: [output.0 as f32, output.1 as f32],
            time,
            shininess: scene.material.shininess,
            frame_index: 0,
            padding: 0,
            pointer: [0.0; 4],
            time_delta: 0.0,
            frame_rate: 60.0,
            padding_2: [0; 2],
            date: [0.0; 4],
            click: [0.0; 4],
            channel_time: [0.0; 4],
            sample_rate: SOUND_RATE,
            padding_3: [0; 3],
        }
    }

    /// This uniform with a pass's inputs' media times and the rate it hears.
    pub fn with_media(self, (channel_time, sample_rate): ([f32; 4], f32)) -> Self {
        Self { channel_time, sample_rate, ..self }
    }

    /// This uniform at `moment`.
    pub fn at(self, moment: &Moment) -> Self {
        let frame_rate = if moment.time_delta > 0.0 { 1.0 / moment.time_delta } else { 60.0 };
        Self {
            time: moment.time,
            time_delta: moment.time_delta,
            frame_rate,
            frame_index: moment.frame_index,
            pointer: moment.pointer,
            click: moment.click,
            date: moment.date,
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use std::mem::offset_of;

    use super::*;

    /// Every member of the WGSL `Frame` sits where the Rust struct puts it.
    #[test]
    fn the_uniform_matches_the_wgsl_struct_member_by_member() {
        let offsets = [
            ("view", offset_of!(FrameUniform, view)),
            ("projection", offset_of!(FrameUniform, projection)),
            ("model", offset_of!(FrameUniform, model)),
            ("normal_matrix", offset_of!(FrameUniform, normal_matrix)),
            ("camera_position", offset_of!(FrameUniform, camera_position)),
            ("light_direction", offset_of!(FrameUniform, light_direction)),
            ("light_ambient", offset_of!(FrameUniform, light_ambient)),
            ("light_diffuse", offset_of!(FrameUniform, light_diffuse)),
            ("light_specular", offset_of!(FrameUniform, light_specular)),
            ("material_ambient", offset_of!(FrameUniform, material_ambient)),
            ("material_diffuse", offset_of!(FrameUniform, material_diffuse)),
            ("material_specular", offset_of!(FrameUniform, material_specular)),
            ("resolution", offset_of!(FrameUniform, resolution)),
            ("output_resolution", offset_of!(FrameUniform, output_resolution)),
            ("time", offset_of!(FrameUniform, time)),
            ("shininess", offset_of!(FrameUniform, shininess)),
            ("frame_index", offset_of!(FrameUniform, frame_index)),
            ("pointer", offset_of!(FrameUniform, pointer)),
            ("time_delta", offset_of!(FrameUniform, time_delta)),
            ("frame_rate", offset_of!(FrameUniform, frame_rate)),
            ("date", offset_of!(FrameUniform, date)),
            ("click", offset_of!(FrameUniform, click)),
            ("channel_time", offset_of!(FrameUniform, channel_time)),
            ("sample_rate", offset_of!(FrameUniform, sample_rate)),
        ];
        let wgsl = crate::shader::engine_frame();
        let members: Vec<(&str, usize)> =
            wgsl.members.iter().map(|member| (member.name.as_str(), member.offset as usize)).collect();
        assert_eq!(members, offsets);
        // WGSL rounds the struct up to its 16-byte alignment; the Rust side pads explicitly.
        assert_eq!(wgsl.size.next_multiple_of(16), FRAME_UNIFORM_SIZE);
    }

    #[test]
    fn dates_are_shadertoys_year_month_day_and_seconds() {
        assert_eq!(shadertoy_date(0.0), [1970.0, 0.0, 1.0, 0.0]);
        // 2025-01-01T12:00:00Z and 2024-02-29T23:59:59Z.
        assert_eq!(shadertoy_date(1_735_732_800.0), [2025.0, 0.0, 1.0, 43_200.0]);
        assert_eq!(shadertoy_date(1_709_251_199.0), [2024.0, 1.0, 29.0, 86_399.0]);
    }

    #[test]
    fn a_press_is_a_click_flagged_for_one_move() {
        let mut moment = Moment::default();
        moment.point([10.0, 20.0, 1.0, 0.0]);
        assert_eq!(moment.click, [10.0, 20.0, 1.0, 1.0]);
        moment.point([12.0, 22.0, 1.0, 0.0]);
        assert_eq!(moment.click, [10.0, 20.0, 0.0, 1.0]);
        moment.point([12.0, 22.0, 0.0, 0.0]);
        assert_eq!(moment.click, [10.0, 20.0, 0.0, 1.0]);
    }
}
