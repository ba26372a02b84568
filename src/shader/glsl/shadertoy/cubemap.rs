//! A Cubemap pass's `main`: the site renders a cube's six faces by calling
//! `mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in
//! vec3 rayDir)` at each texel of each face, `rayDir` the direction a later
//! `texture(iChannelN, rayDir)` reads that texel back at. shaderlab draws
//! the faces into a cross of them (`shader::cube_faces`, one draw a face):
//! the texel's cell is its face, `fragCoord` its place on the face at the
//! texel's centre with y counting the face's rows from its first — the
//! face's t, as the site's framebuffer rows are — and `iResolution` a
//! face's size. `rayOri` is the origin, as on the site.

use crate::shader::cube_faces::{CROSS_CELLS, glsl_functions};

/// The GLSL after a Cubemap pass's code.
pub(super) fn cubemap_postlude() -> String {
    format!(
        "layout(location = 0) out vec4 sl_colour;\n\
         {functions}\
         void main() {{\n\
         \x20   sl_uniforms();\n\
         \x20   float sl_face_size = frame.resolution.x / {columns}.0;\n\
         \x20   vec2 sl_cell = min(floor(gl_FragCoord.xy / sl_face_size), vec2({last_column}.0, {last_row}.0));\n\
         \x20   int sl_face = sl_cube_face(sl_cell);\n\
         \x20   vec2 sl_on_face = gl_FragCoord.xy - sl_cell * sl_face_size;\n\
         \x20   iResolution = vec3(sl_face_size, sl_face_size, 1.0);\n\
         \x20   sl_FragCoord = vec4(sl_on_face, gl_FragCoord.zw);\n\
         \x20   vec4 sl_out = vec4(0.0);\n\
         \x20   if (sl_face >= 0) {{\n\
         \x20       vec3 sl_direction = normalize(sl_cube_direction(sl_face, sl_on_face / sl_face_size));\n\
         \x20       mainCubemap(sl_out, sl_on_face, vec3(0.0), sl_direction);\n\
         \x20   }}\n\
         \x20   sl_colour = sl_out;\n\
         }}\n",
        functions = glsl_functions(),
        columns = CROSS_CELLS.0,
        last_column = CROSS_CELLS.0 - 1,
        last_row = CROSS_CELLS.1 - 1,
    )
}
