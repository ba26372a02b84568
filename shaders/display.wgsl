// The editor's view of a pass texture: the float texels as they are, mapped
// for a screen. Exposure in stops, then a black/white range, one channel or
// luminance, sRGB-encoded into an 8-bit texture egui shows as it is. Texels
// that are NaN, infinite or negative can be flagged in colour.

#import shaderlab::guards

struct Display {
    /// Stops: the value is multiplied by 2^exposure.
    exposure: f32,
    /// The values shown as black and as white, after exposure.
    black: f32,
    white: f32,
    /// 0 RGB, 1 red, 2 green, 3 blue, 4 alpha, 5 luminance (Rec. 709).
    channel: u32,
    /// Bit 0: NaN texels magenta; bit 1: infinite texels cyan; bit 2: negative texels yellow.
    overlays: u32,
}

@group(0) @binding(0) var source: texture_2d<f32>;
@group(0) @binding(1) var<uniform> display: Display;

fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = texel_under(source, uv);
    let any_nan = is_nan(texel.r) || is_nan(texel.g) || is_nan(texel.b) || is_nan(texel.a);
    let any_infinite = is_infinite(texel.r) || is_infinite(texel.g) || is_infinite(texel.b) || is_infinite(texel.a);
    let any_negative = texel.r < 0.0 || texel.g < 0.0 || texel.b < 0.0 || texel.a < 0.0;
    if (display.overlays & 1u) != 0u && any_nan {
        return vec4<f32>(1.0, 0.0, 1.0, 1.0);
    }
    if (display.overlays & 2u) != 0u && any_infinite {
        return vec4<f32>(0.0, 1.0, 1.0, 1.0);
    }
    if (display.overlays & 4u) != 0u && any_negative {
        return vec4<f32>(1.0, 1.0, 0.0, 1.0);
    }
    var value: vec3<f32>;
    switch display.channel {
        case 1u: { value = vec3<f32>(texel.r); }
        case 2u: { value = vec3<f32>(texel.g); }
        case 3u: { value = vec3<f32>(texel.b); }
        case 4u: { value = vec3<f32>(texel.a); }
        case 5u: { value = vec3<f32>(dot(texel.rgb, vec3<f32>(0.2126, 0.7152, 0.0722))); }
        default: { value = texel.rgb; }
    }
    // A range of zero width would divide by zero: keep it at least one step wide.
    let range = max(display.white - display.black, 1e-6);
    let mapped = clamp((value * exp2(display.exposure) - display.black) / range, vec3<f32>(0.0), vec3<f32>(1.0));
    // NaN survives clamp on some drivers: show it as black where no overlay asks for it.
    let shown = select(mapped, vec3<f32>(0.0), vec3<bool>(any_nan));
    return vec4<f32>(encode_srgb(shown), 1.0);
}
