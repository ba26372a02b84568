//! Nothing half-written on a full disk: `export` and `render -o` onto a small
//! tmpfs fail with a message naming the file and the lack of space, leave no
//! partial folder or file behind, and leave an earlier export or image as it
//! was. Mounting needs root (CI runs as root); elsewhere the test says it
//! could not mount and checks nothing.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A small tmpfs, unmounted when dropped.
struct SmallDisk {
    _dir: tempfile::TempDir,
    mount: PathBuf,
}

impl SmallDisk {
    fn mount(size: &str) -> Option<Self> {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let mount = dir.path().join("disk");
        std::fs::create_dir(&mount).expect("creates");
        let mounted = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(&mount)
            .output()
            .is_ok_and(|output| output.status.success());
        mounted.then_some(Self { _dir: dir, mount })
    }
}

impl Drop for SmallDisk {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.mount).status();
    }
}

fn shaderlab(args: &[&str], extra: &Path) -> Output {
    common::binary().args(args).arg(extra).output().expect("the binary runs")
}

/// Every file below `dir` with its bytes.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(folder) = pending.pop() {
        for entry in std::fs::read_dir(&folder).expect("reads").map(|e| e.expect("entry").path()) {
            if entry.is_dir() {
                pending.push(entry);
            } else {
                files.push((entry.clone(), std::fs::read(&entry).expect("reads")));
            }
        }
    }
    files.sort();
    files
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("reads")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into())
        .collect();
    names.sort();
    names
}

#[test]
fn a_full_disk_leaves_no_half_export_and_no_half_image() {
    let Some(disk) = SmallDisk::mount("768k") else {
        println!("skipped: cannot mount a tmpfs here (needs root)");
        return;
    };
    let export = disk.mount.join("export");
    let preset = common::project("presets/bloom.ron");

    // A small export fits; a large one to the same folder does not.
    let small = shaderlab(&["export", preset.to_str().expect("utf-8"), "--size", "16x16", "--dir"], &export);
    assert!(small.status.success(), "{}", String::from_utf8_lossy(&small.stderr));
    let before = snapshot(&export);
    let large = shaderlab(&["export", preset.to_str().expect("utf-8"), "--size", "512x512", "--dir"], &export);
    let stderr = String::from_utf8_lossy(&large.stderr);
    assert!(!large.status.success(), "the large export cannot fit");
    assert!(stderr.starts_with("error:") && stderr.contains("No space left on device"), "{stderr}");
    assert!(stderr.contains(&export.display().to_string()), "names the file in the export folder: {stderr}");
    assert!(!stderr.contains(".export-"), "names the export, not the staging folder: {stderr}");
    assert_eq!(snapshot(&export), before, "the earlier export is unchanged");
    assert_eq!(names_in(&disk.mount), ["export"], "no staging folder is left");

    // A fresh export that cannot fit leaves no folder at all.
    let fresh = disk.mount.join("fresh");
    let failed = shaderlab(&["export", preset.to_str().expect("utf-8"), "--size", "512x512", "--dir"], &fresh);
    assert!(!failed.status.success());
    assert!(!fresh.exists(), "no partial folder");
    assert_eq!(names_in(&disk.mount), ["export"]);

    // An image: the old one stays, and no temporary file is left.
    let image = disk.mount.join("out.exr");
    let fits = shaderlab(&["render", preset.to_str().expect("utf-8"), "--size", "16x16", "-o"], &image);
    assert!(fits.status.success(), "{}", String::from_utf8_lossy(&fits.stderr));
    let old = std::fs::read(&image).expect("reads");
    // Leave less room than the large image needs.
    std::fs::write(disk.mount.join("filler"), vec![0u8; 256 * 1024]).expect("fills");
    let too_big = shaderlab(&["render", preset.to_str().expect("utf-8"), "--size", "512x512", "-o"], &image);
    let stderr = String::from_utf8_lossy(&too_big.stderr);
    assert!(!too_big.status.success());
    assert!(stderr.contains("out.exr") && stderr.contains("No space left on device"), "{stderr}");
    assert_eq!(std::fs::read(&image).expect("reads"), old, "the old image is unchanged");
    assert_eq!(names_in(&disk.mount), ["export", "filler", "out.exr"], "no temporary file is left");
}
