//! Saving without losing data: write a temporary file in the same folder, then rename it over
//! the target (a crash leaves either the old or the new file, never half of one); the first save
//! keeps the original as `NAME.bak`, later saves leave that backup alone.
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

/// Writes `bytes` to `path` atomically (temp file + rename), keeping the original once as
/// `path.bak`.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let write = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()
    };
    if let Err(e) = write() {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::file(
            &tmp,
            format!("cannot write the temporary file: {e}"),
        ));
    }
    let bak = backup_path(path);
    if path.exists() && !bak.exists() {
        if let Err(e) = std::fs::copy(path, &bak) {
            let _ = std::fs::remove_file(&tmp);
            return Err(Error::file(&bak, format!("cannot keep the original: {e}")));
        }
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::file(path, format!("cannot replace the file: {e}"))
    })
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
    let mut modl =
        ModlData::from_file(path).map_err(|e| Error::file(path, format!("cannot read: {e}")))?;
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
