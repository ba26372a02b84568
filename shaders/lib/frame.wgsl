// The engine's `Frame` uniform, the same for every pass: camera, light,
// material, sizes, time, the frame counter and the pointer. Its Rust twin is `FrameUniform` in
// src/graph/frame.rs, checked against this file member by member. A shader
// takes it with `#import shaderlab::frame`; one that declares its own
// `struct Frame` instead is checked against this one member by member.

struct Frame {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    camera_position: vec4<f32>,
    light_direction: vec4<f32>,
    light_ambient: vec4<f32>,
    light_diffuse: vec4<f32>,
    light_specular: vec4<f32>,
    material_ambient: vec4<f32>,
    material_diffuse: vec4<f32>,
    material_specular: vec4<f32>,
    resolution: vec2<f32>,
    output_resolution: vec2<f32>,
    time: f32,
    shininess: f32,
    /// Frames rendered since the start or the last reset: 0 on the first (Shadertoy's iFrame).
    frame_index: u32,
    /// The pointer over the viewport while its button is down, in output
    /// pixels (y down), z = 1 while down; zero before (Shadertoy's iMouse).
    pointer: vec4<f32>,
    /// Seconds from the frame before to this one (Shadertoy's iTimeDelta).
    time_delta: f32,
    /// Frames a second the animation runs at (iFrameRate).
    frame_rate: f32,
    /// Year, month − 1, day, seconds of the day, UTC (iDate).
    date: vec4<f32>,
    /// Where the pointer's button last went down, in output pixels (y down);
    /// z = 1 on the frame it went down, w = 1 once it has (iMouse.zw).
    click: vec4<f32>,
    /// Each of the pass's first four inputs' media time in seconds: an
    /// audio pass's place in its track, else 0 (iChannelTime).
    channel_time: vec4<f32>,
    /// Samples a second of the sound the pass hears: its first audio
    /// input's rate, else 44 100, a Sound pass's always (iSampleRate).
    sample_rate: f32,
}

@group(0) @binding(0) var<uniform> frame: Frame;
