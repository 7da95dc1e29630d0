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
    if let Some(f) = file() {
        save_to(&f, list);
    }
}

/// Writes `list` to `f` atomically. No `.bak`: the list is the viewer's own cache, rewritten
/// on every open, not a file the user made (issue 28 item 7: a `recent.json.bak` was left in
/// the config folder).
fn save_to(f: &std::path::Path, list: &[PathBuf]) {
    if let Some(dir) = f.parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    if let Ok(text) = serde_json::to_string_pretty(list) {
        if let Err(e) = crate::load::save::replace_atomic_unsynced(f, text.as_bytes()) {
            log::warn!("recent files not saved: {e}");
        }
    }
}

#[cfg(test)]
mod save_tests {
    #[test]
    fn saving_twice_leaves_no_backup() {
        let dir = std::env::temp_dir().join(format!("smush_recent_{}", std::process::id()));
        let f = dir.join("recent.json");
        super::save_to(&f, &[std::path::PathBuf::from("/a")]);
        super::save_to(&f, &[std::path::PathBuf::from("/b")]);
        let names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["recent.json"]);
        assert!(std::fs::read_to_string(&f).unwrap().contains("/b"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
