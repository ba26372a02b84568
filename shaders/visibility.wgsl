// What a scene pass shows at each texel, for the debugger: its own vertex
// shaders drawn with these fragments instead of its own, so the rasterizer,
// the depth test and the culling are the pass's and only the colour tells
// which draw won (red: the outline, green: the surface, nothing: the
// background). The engine pairs it with a scene shader's vertex stages.

@fragment
fn outline_shown() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0, 0.0, 0.0, 1.0);
}

@fragment
fn surface_shown() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0, 1.0, 0.0, 1.0);
}
