//! Reload from disk: watches the folders of the open models (notify) and reports which open
//! document a changed file belongs to (the model itself, its materials JSON, or any file in
//! its folder such as a texture).
//!
//! One write can raise several events, some arriving after the viewer already reloaded (an
//! atomic save is a create, a rename and metadata changes). A file is reported only when its
//! content differs from the last time it was reported, so those late events neither reload
//! twice nor ask about a reload when the model was edited meanwhile.
use notify::{RecursiveMode, Watcher};
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver};

/// Called from the watcher's thread when an event arrives: the viewer wakes its window with
/// it, so a change on disk is handled without waiting for the mouse to move.
pub type Waker = std::sync::Arc<std::sync::Mutex<Option<Box<dyn Fn() + Send>>>>;

pub struct FileWatcher {
    watcher: notify::RecommendedWatcher,
    /// Set once the window exists ([`FileWatcher::set_waker`]).
    waker: Waker,
    events: Receiver<notify::Result<notify::Event>>,
    folders: Vec<PathBuf>,
    /// Content hash of each file when it was last reported.
    reported: HashMap<PathBuf, u64>,
}

impl FileWatcher {
    pub fn new() -> notify::Result<Self> {
        let (tx, events) = channel();
        let waker: Waker = Default::default();
        let wake = waker.clone();
        let watcher = notify::recommended_watcher(move |e| {
            let _ = tx.send(e);
            if let Ok(w) = wake.lock() {
                if let Some(w) = w.as_ref() {
                    w();
                }
            }
        })?;
        Ok(FileWatcher {
            watcher,
            waker,
            events,
            folders: Vec::new(),
            reported: HashMap::new(),
        })
    }

    /// `wake` is called (on the watcher's thread) for every event from now on.
    pub fn set_waker(&self, wake: Box<dyn Fn() + Send>) {
        if let Ok(mut w) = self.waker.lock() {
            *w = Some(wake);
        }
    }

    /// Watches the folder holding `model` (or the folder itself), once.
    pub fn watch(&mut self, model: &Path) -> notify::Result<()> {
        let folder = if model.is_dir() {
            model.to_path_buf()
        } else {
            model.parent().map(Path::to_path_buf).unwrap_or_default()
        };
        let folder = if folder.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            folder
        };
        if self.folders.contains(&folder) {
            return Ok(());
        }
        self.watcher.watch(&folder, RecursiveMode::NonRecursive)?;
        self.folders.push(folder);
        Ok(())
    }

    /// Files changed since the last call (created, modified or renamed into place) whose
    /// content is not what it was when last reported. A file that cannot be read (removed) is
    /// reported.
    pub fn changed(&mut self) -> Vec<PathBuf> {
        let mut out = Vec::new();
        while let Ok(e) = self.events.try_recv() {
            let Ok(e) = e else { continue };
            if matches!(
                e.kind,
                notify::EventKind::Modify(_) | notify::EventKind::Create(_)
            ) {
                for p in e.paths {
                    // Our own temp files and backups are not edits.
                    let name = p
                        .file_name()
                        .map(|n| n.to_string_lossy().to_string())
                        .unwrap_or_default();
                    // A write into an unnamed O_TMPFILE inode (how every save starts,
                    // `load::save`) is reported under the name `#INODE`, which never exists.
                    let unnamed = name.starts_with('#') && !p.exists();
                    if !name.starts_with('.')
                        && !name.ends_with(".bak")
                        && !unnamed
                        && !out.contains(&p)
                    {
                        out.push(p);
                    }
                }
            }
        }
        out.retain(|p| match content_hash(p) {
            Some(h) => self.reported.insert(p.clone(), h) != Some(h),
            None => {
                self.reported.remove(p);
                true
            }
        });
        out
    }
}

/// Not a security hash: only tells "same bytes as last time" apart from a real change.
fn content_hash(path: &Path) -> Option<u64> {
    let bytes = std::fs::read(path).ok()?;
    let mut h = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut h);
    Some(h.finish())
}

/// Whether a changed file belongs to the document opened from `model`.
pub fn belongs_to(model: &Path, changed: &Path) -> bool {
    let folder = if model.is_dir() {
        Some(model)
    } else {
        model.parent()
    };
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    };
    match (folder, changed.parent()) {
        (Some(f), Some(c)) => same(f, c),
        _ => false,
    }
}
