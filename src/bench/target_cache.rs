//! The bench's exact targets kept on disk, so a second bench at a size
//! does no f64 work: `BloomTarget` (three Gaussians of the bright pass in
//! f64, seconds to minutes a picture at 1080p) is computed once per
//! picture, size and node settings and written to
//! `target/bench-cache/KEY.target`, KEY a hash of the picture's texels,
//! its size, the σ in pixels, the threshold, the weights and the intensity.
//! What is kept is what the bench compares against: the bloom term, and
//! the levels where they are asked for, as f32 (a relative 6·10⁻⁸ from the
//! f64 sums, far below any error the bench reports). A file that cannot be
//! read or written is no error: the target is computed again.

use std::io::{Read as _, Write as _};
use std::path::{Path, PathBuf};

use crate::atomic_file::write_atomically;
use crate::effect::{BloomSettings, BloomTarget};
use crate::reference::Image64;

/// Bumped when what a target holds or how it is computed changes.
const FORMAT: u64 = 1;
const MAGIC: &[u8; 8] = b"SLTARGET";

/// What the bench needs of a picture's target.
pub struct CachedTarget {
    pub bloom: Image64,
    /// The three levels, where asked for.
    pub levels: Option<[Image64; 3]>,
    /// It was read from the cache rather than computed.
    pub from_cache: bool,
}

/// The folder the bench keeps its targets in.
pub fn cache_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("target").join("bench-cache")
}

/// Where `original`'s target under `settings` is kept in `folder` (with
/// its levels where `levels`).
pub struct TargetFile {
    path: PathBuf,
    levels: bool,
}

impl TargetFile {
    pub fn new(original: &Image64, settings: &BloomSettings, levels: bool, folder: &Path) -> Self {
        let name = format!("{:016x}{}.target", key(original, settings), if levels { "-levels" } else { "" });
        Self { path: folder.join(name), levels }
    }

    /// Whether the cache holds it (it may still turn out damaged, and be computed again).
    pub fn is_cached(&self) -> bool {
        self.path.is_file()
    }

    /// The target, from the cache where it is there, else computed and written there.
    pub fn load_or_compute(&self, original: &Image64, settings: &BloomSettings) -> CachedTarget {
        target_at(&self.path, original, settings, self.levels)
    }
}

/// `original`'s target under `settings`, from `path` where it is there,
/// else computed and written there; with `levels`, its levels too.
fn target_at(path: &Path, original: &Image64, settings: &BloomSettings, levels: bool) -> CachedTarget {
    if let Some(images) = read(path, original, if levels { 4 } else { 1 }) {
        let mut images = images.into_iter();
        let bloom = images.next().unwrap_or_else(|| original.clone());
        let levels = levels.then(|| [(); 3].map(|()| images.next().unwrap_or_else(|| original.clone())));
        return CachedTarget { bloom, levels, from_cache: true };
    }
    let target = computed_target(original, settings, levels);
    let kept: Vec<&Image64> = std::iter::once(&target.bloom).chain(target.levels.iter().flatten()).collect();
    // A cache that cannot be written (a full or read-only disk) only means computing again next time.
    let folder = path.parent().unwrap_or(Path::new("."));
    let _ = std::fs::create_dir_all(folder).and_then(|()| write(path, &kept));
    target
}

/// `original`'s target under `settings` computed in f64 (with its levels where `levels`).
pub fn computed_target(original: &Image64, settings: &BloomSettings, levels: bool) -> CachedTarget {
    let target = BloomTarget::new(original, settings);
    CachedTarget { bloom: target.bloom, levels: levels.then_some(target.levels), from_cache: false }
}

/// FNV-1a over everything the target depends on.
fn key(original: &Image64, settings: &BloomSettings) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut feed = |bytes: &[u8]| {
        for &byte in bytes {
            hash = (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    feed(&FORMAT.to_le_bytes());
    feed(&original.width.to_le_bytes());
    feed(&original.height.to_le_bytes());
    for texel in &original.texels {
        for value in texel {
            feed(&value.to_le_bytes());
        }
    }
    let sigmas = settings.sigma_pixels(original.height);
    for value in sigmas.iter().chain(&settings.weights).chain([&settings.threshold, &settings.intensity]) {
        feed(&value.to_le_bytes());
    }
    hash
}

/// Writes `images` (RGB as f32, alpha 1 implied) after a header.
fn write(path: &Path, images: &[&Image64]) -> std::io::Result<()> {
    write_atomically(path, |file| {
        let mut out = std::io::BufWriter::new(file);
        out.write_all(MAGIC)?;
        for image in images {
            out.write_all(&image.width.to_le_bytes())?;
            out.write_all(&image.height.to_le_bytes())?;
            for texel in &image.texels {
                for value in &texel[..3] {
                    out.write_all(&(*value as f32).to_le_bytes())?;
                }
            }
        }
        out.flush()
    })
}

/// `count` images of `like`'s size from `path`, or `None` where the file is
/// missing, short, or of another size.
fn read(path: &Path, like: &Image64, count: usize) -> Option<Vec<Image64>> {
    let mut file = std::io::BufReader::new(std::fs::File::open(path).ok()?);
    let mut magic = [0u8; 8];
    file.read_exact(&mut magic).ok()?;
    if &magic != MAGIC {
        return None;
    }
    let mut word = [0u8; 4];
    let mut images = Vec::with_capacity(count);
    for _ in 0..count {
        file.read_exact(&mut word).ok()?;
        let width = u32::from_le_bytes(word);
        file.read_exact(&mut word).ok()?;
        let height = u32::from_le_bytes(word);
        if (width, height) != (like.width, like.height) {
            return None;
        }
        let mut bytes = vec![0u8; like.texels.len() * 12];
        file.read_exact(&mut bytes).ok()?;
        let texels = bytes
            .chunks_exact(12)
            .map(|rgb| {
                let value = |at: usize| f64::from(f32::from_le_bytes([rgb[at], rgb[at + 1], rgb[at + 2], rgb[at + 3]]));
                [value(0), value(4), value(8), 1.0]
            })
            .collect();
        images.push(Image64 { width, height, texels });
    }
    Some(images)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn picture() -> Image64 {
        Image64 {
            width: 24,
            height: 16,
            texels: (0..24 * 16)
                .map(|i| if i % 37 == 0 { [4.0, 2.0, 1.0, 1.0] } else { [0.1, 0.2, 0.3, 1.0] })
                .collect(),
        }
    }

    #[test]
    fn a_target_is_read_back_as_computed_and_its_key_follows_every_setting() {
        let folder = std::env::temp_dir().join(format!("shaderlab-target-cache-{}", std::process::id()));
        let (original, settings) = (picture(), BloomSettings::default());
        let target_of = |original: &Image64, settings: &BloomSettings, levels: bool| {
            TargetFile::new(original, settings, levels, &folder).load_or_compute(original, settings)
        };
        assert!(!TargetFile::new(&original, &settings, true, &folder).is_cached());
        let computed = target_of(&original, &settings, true);
        assert!(!computed.from_cache);
        assert!(TargetFile::new(&original, &settings, true, &folder).is_cached());
        let cached = target_of(&original, &settings, true);
        assert!(cached.from_cache, "the second time from the cache");
        let close = |a: &Image64, b: &Image64| {
            a.texels
                .iter()
                .zip(&b.texels)
                .all(|(x, y)| x.iter().zip(y).all(|(p, q)| (p - q).abs() <= 1e-6 * q.abs().max(1.0)))
        };
        assert!(close(&cached.bloom, &computed.bloom));
        let (cached_levels, computed_levels) = (cached.levels.expect("levels"), computed.levels.expect("levels"));
        assert!(cached_levels.iter().zip(&computed_levels).all(|(a, b)| close(a, b)));
        let other = BloomSettings { threshold: settings.threshold + 0.01, ..settings.clone() };
        assert!(!target_of(&original, &other, false).from_cache, "another threshold, another target");
        let mut brighter = original.clone();
        brighter.texels[5][0] += 1.0;
        assert_ne!(key(&brighter, &settings), key(&original, &settings));
        // A damaged file is computed again.
        for entry in std::fs::read_dir(&folder).expect("lists").flatten() {
            std::fs::write(entry.path(), b"SLTARGET\x01").expect("writes");
        }
        assert!(!target_of(&original, &settings, true).from_cache);
        let _ = std::fs::remove_dir_all(&folder);
    }
}
