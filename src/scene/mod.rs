//! What a scene pass draws: a mesh (built in or from an OBJ file), seen by an
//! orbit camera, lit by one directional light, with the seed's material terms.

mod builtin;
mod camera;
mod lighting;
mod mesh;
mod model;
mod obj;

pub use builtin::{BUILTIN_MODELS, builtin_mesh};
pub use camera::OrbitCamera;
pub use lighting::{Light, Material};
pub use mesh::{Mesh, Vertex};
pub use model::{ModelError, load_model};
pub use obj::load_obj;
