//! Saving without losing data: write a temporary file in the same folder, fsync it, rename it
//! over the target and fsync the folder (a crash or a full disk leaves either the old or the
//! new file, never half of one). The first save keeps the original as `NAME.bak`, written the
//! same way (so a failed copy never leaves a truncated backup that later saves would keep);
//! later saves leave that backup alone. The new file gets the original's permissions.
//!
//! Symlinks are followed: saving through `model.numatb -> ../shared/model.numatb` replaces the
//! link's target (the link stays a link) and keeps the backup next to the target.
use crate::error::{Error, Result};
use crate::load::matl_json::to_matl;
use crate::scene::Material;
use ssbh_data::matl_data::MatlData;
use ssbh_data::modl_data::ModlData;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `model.numatb` → `model.numatb.bak`.
pub fn backup_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".bak");
    path.with_file_name(name)
}

fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Flushes a folder's entries (the rename) to disk. Not every platform can open a folder;
/// there the rename is as durable as the OS makes it.
fn sync_dir(dir: &Path) {
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

/// Symlinks resolved to the file they name (see the module docs); other paths as given.
fn resolve(path: &Path) -> PathBuf {
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
        }
        _ => path.to_path_buf(),
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, without
/// a backup (exported JSON), synced to disk. `perms` (the replaced file's) is applied first.
pub fn replace_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let path = resolve(path);
    let perms = std::fs::metadata(&path).ok().map(|m| m.permissions());
    replace_with(&path, bytes, perms, Durability::ToDisk)
}

/// [`replace_atomic`] without the two fsyncs, for outputs that can be made again (rendered
/// images): a killed process still leaves the old file or the new one, never half of one (the
/// rename is atomic and the page cache outlives the process); only a power cut right after
/// could lose the new file. The fsyncs cost ≈10 ms an image here, a fifth of a 256² batch's
/// time per image.
pub fn replace_atomic_unsynced(path: &Path, bytes: &[u8]) -> Result<()> {
    let path = resolve(path);
    let perms = std::fs::metadata(&path).ok().map(|m| m.permissions());
    replace_with(&path, bytes, perms, Durability::KillSafe)
}

#[derive(Clone, Copy, PartialEq)]
enum Durability {
    /// Survives a power cut: the file and its folder are fsynced.
    ToDisk,
    /// Survives a kill of the process only.
    KillSafe,
}

fn replace_with(
    path: &Path,
    bytes: &[u8],
    perms: Option<std::fs::Permissions>,
    sync: Durability,
) -> Result<()> {
    let dir = parent_dir(path);
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let write = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        if let Some(p) = &perms {
            f.set_permissions(p.clone())?;
        }
        match sync {
            Durability::ToDisk => f.sync_all(),
            Durability::KillSafe => Ok(()),
        }
    };
    if let Err(e) = write() {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::file(
            &tmp,
            format!("cannot write the temporary file: {e}"),
        ));
    }
    if let Err(e) = std::fs::rename(&tmp, path) {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::file(path, format!("cannot replace the file: {e}")));
    }
    if sync == Durability::ToDisk {
        sync_dir(&dir);
    }
    Ok(())
}

/// Writes `bytes` to `path` atomically (temp file + rename), keeping the original once as
/// `path.bak` (itself written atomically, with the original's permissions).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let path = resolve(path);
    let meta = std::fs::metadata(&path).ok();
    let bak = backup_path(&path);
    if meta.is_some() && !bak.exists() {
        let original = std::fs::read(&path).map_err(|e| Error::file(&path, e))?;
        let perms = meta.as_ref().map(|m| m.permissions());
        // Saves report each file's problem as `Error::File` (see its doc), so the reason can be
        // re-worded for the backup.
        replace_with(&bak, &original, perms, Durability::ToDisk).map_err(|e| match e {
            Error::File { reason, .. } => {
                Error::file(&bak, format!("cannot keep the original: {reason}"))
            }
            other => other,
        })?;
    }
    replace_with(
        &path,
        bytes,
        meta.map(|m| m.permissions()),
        Durability::ToDisk,
    )
}

/// Saves materials to a `model.numatb` through ssbh_data, atomically. The file being replaced
/// (when readable) fixes each material's parameter order and the version, so untouched values
/// write back unchanged; `renames` (old, new label) finds a renamed material's original entry.
pub fn save_numatb(
    path: &Path,
    materials: &[Material],
    renames: &[(String, String)],
) -> Result<()> {
    let original = if path.exists() {
        MatlData::from_file(path).ok().map(|mut o| {
            for e in &mut o.entries {
                e.material_label = renamed(&e.material_label, renames);
            }
            o
        })
    } else {
        None
    };
    let data = to_matl(materials, original.as_ref());
    let mut buf = std::io::Cursor::new(Vec::new());
    data.write(&mut buf)
        .map_err(|e| Error::file(path, format!("cannot encode the materials: {e}")))?;
    write_atomic(path, &buf.into_inner())
}

/// Rewrites the mesh → material assignment of a `model.numdlb` after materials were renamed
/// (old, new label), atomically with its `.bak`; everything else is written back as read.
pub fn save_numdlb_renames(path: &Path, renames: &[(String, String)]) -> Result<()> {
    let mut modl = ModlData::from_file(path).map_err(|e| {
        Error::file(
            path,
            format!("cannot read: {}", crate::load::error::one_line(&e)),
        )
    })?;
    for e in &mut modl.entries {
        e.material_label = renamed(&e.material_label, renames);
    }
    let mut buf = std::io::Cursor::new(Vec::new());
    modl.write(&mut buf)
        .map_err(|e| Error::file(path, format!("cannot encode the model: {e}")))?;
    write_atomic(path, &buf.into_inner())
}

/// The label after `renames`, applied all at once (a swap A↔B works).
fn renamed(label: &str, renames: &[(String, String)]) -> String {
    renames
        .iter()
        .find(|(old, _)| old == label)
        .map(|(_, new)| new.clone())
        .unwrap_or_else(|| label.to_string())
}
