//! How `import` binds a cubemap or volume channel that reads a file: the
//! site's `/media/a/NAME.png` cube is six files, `NAME.png` and
//! `NAME_1.png` … `NAME_5.png`, and its volume one `.bin`, each looked for
//! beside the JSON (or in `textures/` or `media/a/` there) and copied into
//! the imported folder as a cube image or volume pass. One that is not all
//! there reads black, as the site shows a channel that has not loaded,
//! with a warning: a cube of one black texel a face (`black_cube`), a
//! volume of one (`black_volume`), written into the folder. (A cubemap
//! channel reading a Cubemap pass is bound as a buffer is, in
//! `import_channels.rs`.)

use std::collections::BTreeMap;
use std::path::Path;

use super::JobError;
use super::import::{SiteInput, refused};
use super::import_channels::{copy_into, found_beside, stem_of, unused_name};
use crate::preset::PassDesc;

/// Where an import keeps its cube faces and volumes.
const CUBE_FOLDER: &str = "textures";
const VOLUME_FOLDER: &str = "volumes";
const BLACK_CUBE: &str = "black_cube";
const BLACK_VOLUME: &str = "black_volume";

/// The cube image and volume passes an import's channels read.
#[derive(Default)]
pub(super) struct ShapedInputs {
    /// The pass of each cube's first face file (and whether it is read upside down).
    cubes: BTreeMap<(String, bool), String>,
    /// The pass of each volume file.
    volumes: BTreeMap<String, String>,
    reads_black_cube: bool,
    reads_black_volume: bool,
}

impl ShapedInputs {
    /// The pass a `cubemap` or `volume` channel reading a file reads,
    /// its files copied into `staging`; black (named in `warnings`) where
    /// they are not all beside the JSON `file`.
    pub fn bind(
        &mut self,
        (file, staging): (&Path, &Path),
        input: &SiteInput,
        place: &str,
        warnings: &mut Vec<String>,
    ) -> Result<String, JobError> {
        let name = input.source.rsplit('/').next().unwrap_or_default().to_string();
        if name.is_empty() || name.contains(['\\', '\0']) || name.starts_with('.') {
            return Err(refused(
                file,
                format!("{place} names the {} {:?}: only /media/a/FILE is taken", input.kind, input.source),
            ));
        }
        let cube = input.kind == "cubemap";
        let site_media =
            input.source.strip_suffix(name.as_str()).is_some_and(|prefix| prefix.is_empty() || prefix == "/media/a/");
        if !site_media {
            warnings.push(format!(
                "{place}: the {} {:?} is not one of the site's /media/a/ files (nor a pass's output): it reads black (0, 0, 0, 0)",
                input.kind, input.source
            ));
            return Ok(self.black(cube));
        }
        let files = if cube { cube_face_names(&name) } else { vec![name.clone()] };
        let found: Vec<_> = files.iter().map(|face| found_beside(file, CUBE_FOLDER, face)).collect();
        let missing: Vec<&String> =
            files.iter().zip(&found).filter(|(_, at)| at.is_none()).map(|(face, _)| face).collect();
        if !missing.is_empty() {
            let names: Vec<&str> = missing.iter().map(|face| face.as_str()).collect();
            warnings.push(format!(
                "{place}: the {} file(s) {} are neither beside the JSON nor in textures/ or media/a/ there: it reads black (0, 0, 0, 0); put them in the imported folder and bind a {} pass",
                input.kind,
                names.join(", "),
                if cube { "cube_image" } else { "volume" }
            ));
            return Ok(self.black(cube));
        }
        let upside_down = cube && input.sampler["vflip"].as_str() == Some("true");
        let folder = if cube { CUBE_FOLDER } else { VOLUME_FOLDER };
        let key = (name.clone(), upside_down);
        if let Some(pass) = if cube { self.cubes.get(&key) } else { self.volumes.get(&name) } {
            return Ok(pass.clone());
        }
        for (face, at) in files.iter().zip(found.iter().flatten()) {
            copy_into(staging, folder, face, (file, at))?;
        }
        let stem = stem_of(&name, if cube { "cube" } else { "volume" });
        let taken = |pass: &String| self.cubes.values().chain(self.volumes.values()).any(|other| other == pass);
        let pass = match (cube, upside_down) {
            (true, true) => unused_name(&format!("cube_{stem}_upside_down"), taken),
            (true, false) => unused_name(&format!("cube_{stem}"), taken),
            (false, _) => unused_name(&format!("volume_{stem}"), taken),
        };
        match cube {
            true => self.cubes.insert(key, pass.clone()),
            false => self.volumes.insert(name, pass.clone()),
        };
        Ok(pass)
    }

    /// The black cube or volume, written by `finish`.
    fn black(&mut self, cube: bool) -> String {
        match cube {
            true => self.reads_black_cube = true,
            false => self.reads_black_volume = true,
        }
        (if cube { BLACK_CUBE } else { BLACK_VOLUME }).to_string()
    }

    /// The passes of the cubes and volumes bound, the black ones' files written into `staging`.
    pub fn finish(self, staging: &Path) -> Result<Vec<PassDesc>, JobError> {
        let mut passes: Vec<PassDesc> = Vec::new();
        for ((name, upside_down), pass) in self.cubes {
            let cube_image = Some(format!("{CUBE_FOLDER}/{name}"));
            passes.push(PassDesc { cube_image, as_stored: true, upside_down, ..PassDesc::named(&pass) });
        }
        for (name, pass) in self.volumes {
            passes.push(PassDesc { volume: Some(format!("{VOLUME_FOLDER}/{name}")), ..PassDesc::named(&pass) });
        }
        let write = |folder: &str, name: &str, bytes: Vec<u8>| {
            let path = staging.join(folder).join(name);
            std::fs::create_dir_all(staging.join(folder))
                .and_then(|()| std::fs::write(&path, bytes))
                .map_err(|error| JobError::Io { path, action: "cannot write it", reason: error.to_string() })
        };
        if self.reads_black_cube {
            // A cross of six faces one texel a side: 4×3 texels of (0, 0, 0, 0).
            let mut png = Vec::new();
            image::RgbaImage::new(4, 3)
                .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
                .map_err(|error| refused(staging, error.to_string()))?;
            let file = format!("{BLACK_CUBE}.png");
            write(CUBE_FOLDER, &file, png)?;
            let cube_image = Some(format!("{CUBE_FOLDER}/{file}"));
            passes.push(PassDesc { cube_image, as_stored: true, ..PassDesc::named(BLACK_CUBE) });
        }
        if self.reads_black_volume {
            let file = format!("{BLACK_VOLUME}.bin");
            write(VOLUME_FOLDER, &file, crate::volume_file::volume_bytes([1, 1, 1], 4, &[0; 4]))?;
            passes.push(PassDesc { volume: Some(format!("{VOLUME_FOLDER}/{file}")), ..PassDesc::named(BLACK_VOLUME) });
        }
        Ok(passes)
    }
}

/// The site's six face files of the cube whose first face is `name`.
fn cube_face_names(name: &str) -> Vec<String> {
    let (stem, extension) = name.rsplit_once('.').unwrap_or((name, ""));
    std::iter::once(name.to_string()).chain((1..6).map(|k| format!("{stem}_{k}.{extension}"))).collect()
}
