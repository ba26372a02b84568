// The engine's `Frame` uniform for GLSL passes (`#include <shaderlab/frame.glsl>`):
// the uniform block at set 0, binding 0, member for member as lib/frame.wgsl
// declares it (std140 places every member at the same offset as WGSL's
// uniform layout does), which the engine checks whenever a shader includes it.
layout(set = 0, binding = 0) uniform Frame {
    mat4 view;
    mat4 projection;
    mat4 model;
    // Inverse transpose of the model matrix's 3×3, in a mat4.
    mat4 normal_matrix;
    vec4 camera_position;
    vec4 light_direction;
    vec4 light_ambient;
    vec4 light_diffuse;
    vec4 light_specular;
    vec4 material_ambient;
    vec4 material_diffuse;
    vec4 material_specular;
    // This pass's target size in pixels, and the preset's output size.
    vec2 resolution;
    vec2 output_resolution;
    float time;
    float shininess;
    // Frames rendered since the start or the last reset: 0 on the first (Shadertoy's iFrame).
    uint frame_index;
    // The pointer over the viewport while its button is down, in output
    // pixels (y down), z = 1 while down; zero before (Shadertoy's iMouse).
    vec4 pointer;
    // Seconds from the frame before to this one (Shadertoy's iTimeDelta).
    float time_delta;
    // Frames a second the animation runs at (iFrameRate).
    float frame_rate;
    // Year, month − 1, day, seconds of the day, UTC (iDate).
    vec4 date;
    // Where the pointer's button last went down, in output pixels (y down);
    // z = 1 on the frame it went down, w = 1 once it has (iMouse.zw).
    vec4 click;
    // Each of the pass's first four inputs' media time in seconds: an
    // audio pass's place in its track, else 0 (iChannelTime).
    vec4 channel_time;
    // Samples a second of the sound the pass hears: its first audio
    // input's rate, else 44 100, a Sound pass's always (iSampleRate).
    float sample_rate;
} frame;
