//! The GLSL 4.50 a legacy file is wrapped in (`mod.rs` says why): before
//! its text, the prelude — the engine's `Frame`, the fixed-function state as
//! variables and macros over it, the `Params` block of the loose uniforms,
//! the inputs, the varyings at their locations, and `main` renamed; after
//! it, the postlude — the real `main`, which fills that state from the
//! engine's values, calls the author's `main` and writes what it wrote out.

use std::fmt::Write as _;

use super::{Declarations, Refusal, copy_params, params_block};

/// The author's `main`, as the prelude renames it.
const AUTHOR_MAIN: &str = "sl_author_main";

/// The varying that carries `gl_TexCoord[0]` from a vertex file to its fragment file.
const TEXCOORD_VARYING: &str = "sl_TexCoord0";

/// What surrounds one legacy file.
pub(crate) struct Wrapping {
    pub prelude: String,
    pub postlude: String,
}

/// Which of the two files a refusal is about.
pub(crate) enum Culprit {
    Fragment(Refusal),
    Vertex(Refusal),
}

/// The wrapping of a fragment file and, for a scene pass, its vertex file.
pub fn wrap(fragment: &Declarations, vertex: Option<&Declarations>) -> Result<(Wrapping, Option<Wrapping>), Culprit> {
    let mut uniforms = fragment.uniforms.clone();
    for uniform in vertex.iter().flat_map(|vertex| &vertex.uniforms) {
        match uniforms.iter().find(|known| known.name == uniform.name) {
            Some(known) if known.ty != uniform.ty => {
                let span = vertex
                    .and_then(|vertex| vertex.varyings.first().map(|(_, _, span)| *span))
                    .unwrap_or_else(|| naga::Span::new(0, 1));
                return Err(Culprit::Vertex(Refusal {
                    span,
                    message: format!(
                        "uniform {} is a {} here and a {} in the fragment shader",
                        uniform.name, uniform.ty, known.ty
                    ),
                }));
            }
            Some(_) => {}
            None => uniforms.push(uniform.clone()),
        }
    }
    let Some(vertex) = vertex else {
        if let Some((_, _, span)) = fragment.varyings.first() {
            return Err(Culprit::Fragment(Refusal {
                span: *span,
                message: "a filter pass's only input from the vertex stage is its uv (gl_TexCoord[0]): a varying needs a scene pass with a vertex file".to_string(),
            }));
        }
        let block = params_block(&uniforms, None);
        return Ok((filter(fragment, &block, &uniforms), None));
    };
    if let Some((name, span)) = fragment.samplers.get(1) {
        return Err(Culprit::Fragment(Refusal {
            span: *span,
            message: format!(
                "{name}: a scene pass reads one texture, the ramp the engine generates; this is its second"
            ),
        }));
    }
    let ramp = fragment.samplers.first().map(|(name, _)| name.as_str());
    let block = params_block(&uniforms, ramp);
    let mut locations: Vec<(String, String)> =
        vertex.varyings.iter().map(|(ty, name, _)| (ty.clone(), name.clone())).collect();
    if vertex.fixed.contains(&"TexCoord") {
        locations.push(("vec4".to_string(), TEXCOORD_VARYING.to_string()));
    }
    for (ty, name, span) in &fragment.varyings {
        match locations.iter().find(|(_, known)| known == name) {
            Some((known, _)) if known == ty => {}
            Some((known, _)) => {
                return Err(Culprit::Fragment(Refusal {
                    span: *span,
                    message: format!("varying {name} is a {ty} here and a {known} in the vertex shader"),
                }));
            }
            None => {
                return Err(Culprit::Fragment(Refusal {
                    span: *span,
                    message: format!("varying {name} is not written by the vertex shader"),
                }));
            }
        }
    }
    if fragment.fixed.contains(&"TexCoord") && !vertex.fixed.contains(&"TexCoord") {
        return Err(Culprit::Fragment(Refusal {
            span: naga::Span::new(0, 1),
            message: "gl_TexCoord[0] is read here but the vertex shader does not write it".to_string(),
        }));
    }
    let fragment_wrapping = scene_fragment(fragment, &block, &uniforms, &locations);
    let vertex_wrapping = scene_vertex(vertex, &block, &uniforms, &locations);
    Ok((fragment_wrapping, Some(vertex_wrapping)))
}

/// What every stage's prelude starts with: the version, the `Frame`, the
/// fixed-function state that reads it, the old names of texture functions.
fn common_prelude(declarations: &Declarations, block: &str) -> String {
    let mut prelude = String::from(
        "#version 450\n\
         #include <shaderlab/frame.glsl>\n\
         // gl_LightSource[0] and gl_FrontMaterial as OpenGL 2 keeps them, filled by main below.\n\
         struct sl_LightSourceParameters { vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; };\n\
         struct sl_MaterialParameters { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };\n\
         sl_LightSourceParameters sl_LightSource[1];\n\
         sl_MaterialParameters sl_FrontMaterial;\n\
         #define sl_ModelViewMatrix (frame.view * frame.model)\n\
         #define sl_ProjectionMatrix (frame.projection)\n\
         #define sl_ModelViewProjectionMatrix (frame.projection * (frame.view * frame.model))\n\
         // The inverse transpose of the model-view's 3×3 (the view is a rotation and a shift).\n\
         #define sl_NormalMatrix (mat3(frame.view) * mat3(frame.normal_matrix))\n\
         vec4 sl_FragColor;\n\
         vec4 sl_TexCoord[1];\n",
    );
    prelude.push_str(block);
    for (index, (name, _)) in declarations.samplers.iter().enumerate() {
        let _ = writeln!(
            prelude,
            "layout(set = 2, binding = {}) uniform texture2D sl_{name}_texture;\nlayout(set = 2, binding = {}) uniform sampler sl_{name}_sampler;\n#define {name} sampler2D(sl_{name}_texture, sl_{name}_sampler)",
            2 * index,
            2 * index + 1
        );
    }
    // After the declarations above, whose type texture2D is not the old function.
    prelude.push_str("#define texture2D texture\n#define texture2DLod textureLod\n");
    prelude
}

/// The statements of `main` that fill the fixed-function state `declarations` reads.
fn fill_state(declarations: &Declarations, uniforms: &[super::LooseUniform]) -> String {
    let mut fill = String::new();
    if declarations.fixed.contains(&"LightSource") {
        fill.push_str("    sl_LightSource[0] = sl_LightSourceParameters(frame.light_ambient, frame.light_diffuse, frame.light_specular, frame.view * vec4(frame.light_direction.xyz, 0.0));\n");
    }
    if declarations.fixed.contains(&"FrontMaterial") {
        fill.push_str("    sl_FrontMaterial = sl_MaterialParameters(vec4(0.0, 0.0, 0.0, 1.0), frame.material_ambient, frame.material_diffuse, frame.material_specular, frame.shininess);\n");
    }
    fill.push_str(&copy_params(uniforms));
    fill
}

fn filter(fragment: &Declarations, block: &str, uniforms: &[super::LooseUniform]) -> Wrapping {
    let mut prelude = common_prelude(fragment, block);
    if fragment.fixed.contains(&"TexCoord") {
        prelude.push_str("layout(location = 0) in vec2 sl_uv;\n");
    }
    let _ = writeln!(prelude, "#define main {AUTHOR_MAIN}");
    let mut postlude = String::from("#undef main\n");
    let mut body = fill_state(fragment, uniforms);
    if fragment.fixed.contains(&"TexCoord") {
        body.insert_str(0, "    sl_TexCoord[0] = vec4(sl_uv, 0.0, 1.0);\n");
    }
    finish(&mut postlude, fragment, body);
    Wrapping { prelude, postlude }
}

fn scene_fragment(
    fragment: &Declarations,
    block: &str,
    uniforms: &[super::LooseUniform],
    locations: &[(String, String)],
) -> Wrapping {
    let mut prelude = common_prelude(fragment, block);
    for (location, (ty, name)) in locations.iter().enumerate() {
        if fragment.varyings.iter().any(|(_, declared, _)| declared == name) {
            let _ = writeln!(prelude, "layout(location = {location}) in {ty} {name};");
        }
    }
    let _ = writeln!(prelude, "#define main {AUTHOR_MAIN}");
    let mut postlude = String::from("#undef main\n");
    let mut body = fill_state(fragment, uniforms);
    if let Some(location) = locations.iter().position(|(_, name)| name == TEXCOORD_VARYING)
        && fragment.fixed.contains(&"TexCoord")
    {
        let _ = writeln!(postlude, "layout(location = {location}) in vec4 {TEXCOORD_VARYING};");
        body.insert_str(0, &format!("    sl_TexCoord[0] = {TEXCOORD_VARYING};\n"));
    }
    finish(&mut postlude, fragment, body);
    Wrapping { prelude, postlude }
}

fn scene_vertex(
    vertex: &Declarations,
    block: &str,
    uniforms: &[super::LooseUniform],
    locations: &[(String, String)],
) -> Wrapping {
    let mut prelude = common_prelude(vertex, block);
    prelude.push_str(
        "layout(location = 0) in vec3 sl_position;\n\
         layout(location = 1) in vec3 sl_normal;\n\
         layout(location = 2) in vec2 sl_uv;\n\
         vec4 sl_Vertex;\n\
         vec3 sl_Normal;\n\
         vec4 sl_MultiTexCoord0;\n\
         // OpenGL's ftransform(): the fixed pipeline's own transform of gl_Vertex.\n\
         vec4 ftransform() { return frame.projection * (frame.view * (frame.model * sl_Vertex)); }\n",
    );
    for (location, (ty, name)) in locations.iter().enumerate() {
        if name != TEXCOORD_VARYING {
            let _ = writeln!(prelude, "layout(location = {location}) out {ty} {name};");
        }
    }
    let _ = writeln!(prelude, "#define main {AUTHOR_MAIN}");
    let mut postlude = String::from("#undef main\n");
    let mut body = String::from(
        "    sl_Vertex = vec4(sl_position, 1.0);\n    sl_Normal = sl_normal;\n    sl_MultiTexCoord0 = vec4(sl_uv, 0.0, 1.0);\n",
    );
    body.push_str(&fill_state(vertex, uniforms));
    let mut after = String::new();
    if let Some(location) = locations.iter().position(|(_, name)| name == TEXCOORD_VARYING) {
        let _ = writeln!(postlude, "layout(location = {location}) out vec4 {TEXCOORD_VARYING};");
        let _ = writeln!(after, "    {TEXCOORD_VARYING} = sl_TexCoord[0];");
    }
    let _ = write!(postlude, "void main() {{\n{body}    {AUTHOR_MAIN}();\n{after}}}\n");
    Wrapping { prelude, postlude }
}

/// The fragment stage's `main`: `body`, the author's `main`, and `gl_FragColor` out.
fn finish(postlude: &mut String, fragment: &Declarations, body: String) {
    let writes_colour = fragment.fixed.contains(&"FragColor");
    if writes_colour {
        postlude.push_str("layout(location = 0) out vec4 sl_colour;\n");
    }
    let out = if writes_colour { "    sl_colour = sl_FragColor;\n" } else { "" };
    let _ = write!(postlude, "void main() {{\n{body}    {AUTHOR_MAIN}();\n{out}}}\n");
}
