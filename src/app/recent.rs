//! The recent-files list, kept beside the user presets (`…/smush_viewer/recent.json`).
//! Not kept when `SMUSH_VIEWER_NO_STATE` is set (tests).
use std::path::PathBuf;

fn file() -> Option<PathBuf> {
    if std::env::var_os("SMUSH_VIEWER_NO_STATE").is_some() {
        return None;
    }
    super::presets::user_file().map(|p| p.with_file_name("recent.json"))
}

/// The list as saved, without the relative paths and repeats older versions kept.
pub fn load() -> Vec<PathBuf> {
    let list: Vec<PathBuf> = file()
        .and_then(|f| std::fs::read_to_string(f).ok())
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or_default();
    let mut out: Vec<PathBuf> = Vec::new();
    for p in list {
        if p.is_absolute() && !out.contains(&p) {
            out.push(p);
        }
    }
    out
}

pub fn save(list: &[PathBuf]) {
    let Some(f) = file() else { return };
    if let Some(dir) = f.parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    if let Ok(text) = serde_json::to_string_pretty(list) {
        if let Err(e) = crate::load::save::write_atomic(&f, text.as_bytes()) {
            log::warn!("recent files not saved: {e}");
        }
    }
}
