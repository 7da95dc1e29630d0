//! Watches a shader folder (notify) so the viewer can reload the WGSL when a file changes.
//!
//! The viewer polls once a frame; [`ShaderWatcher::poll`] is cheap (drains a channel, no
//! `Device`). A change is reported once the folder has been quiet for [`DEBOUNCE`], because
//! editors save in several steps (truncate + write, or write a temporary file + rename).
use crate::error::{Error, Result};
use notify::Watcher;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// How long the folder must be quiet after a change before it is reported.
pub const DEBOUNCE: Duration = Duration::from_millis(100);

pub struct ShaderWatcher {
    dir: PathBuf,
    _watcher: notify::RecommendedWatcher,
    events: mpsc::Receiver<notify::Result<notify::Event>>,
    last_change: Option<Instant>,
    /// The last error the watcher reported (e.g. the folder was removed), for the UI.
    pub error: Option<String>,
}

impl ShaderWatcher {
    /// Watches `dir` (not recursive). Errors name the folder.
    pub fn new(dir: &Path) -> Result<Self> {
        if !dir.is_dir() {
            return Err(Error::file(dir, "not a folder"));
        }
        let (tx, events) = mpsc::channel();
        let mut watcher = notify::recommended_watcher(tx).map_err(|e| Error::file(dir, e))?;
        watcher
            .watch(dir, notify::RecursiveMode::NonRecursive)
            .map_err(|e| Error::file(dir, e))?;
        Ok(ShaderWatcher {
            dir: dir.to_path_buf(),
            _watcher: watcher,
            events,
            last_change: None,
            error: None,
        })
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Cheap, never blocks: true once after a `.wgsl` file in the folder was created, changed,
    /// renamed or removed and the folder has been quiet for [`DEBOUNCE`] since.
    pub fn poll(&mut self) -> bool {
        while let Ok(event) = self.events.try_recv() {
            match event {
                Ok(e) if is_shader_change(&e) => self.last_change = Some(Instant::now()),
                Ok(_) => {}
                Err(e) => {
                    log::warn!("{}: watching shaders: {e}", self.dir.display());
                    self.error = Some(format!("{}: {e}", self.dir.display()));
                }
            }
        }
        match self.last_change {
            Some(t) if t.elapsed() >= DEBOUNCE => {
                self.last_change = None;
                true
            }
            _ => false,
        }
    }
}

fn is_shader_change(e: &notify::Event) -> bool {
    use notify::EventKind;
    matches!(
        e.kind,
        EventKind::Create(_) | EventKind::Modify(_) | EventKind::Remove(_) | EventKind::Any
    ) && e
        .paths
        .iter()
        .any(|p| p.extension().is_some_and(|x| x == "wgsl"))
}
