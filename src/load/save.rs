//! Saving without losing data: write a temporary file in the same folder, fsync it, rename it
//! over the target and fsync the folder (a crash or a full disk leaves either the old or the
//! new file, never half of one). The first save keeps the original as `NAME.bak`, written the
//! same way (so a failed copy never leaves a truncated backup that later saves would keep);
//! later saves leave that backup alone. The new file gets the original's permissions. On Linux
//! the temporary file is an unnamed `O_TMPFILE` inode, given a name only for the rename, so a
//! kill mid-write leaves nothing behind (a named `.NAME.PID.tmp` where the file system has no
//! `O_TMPFILE`).
//!
//! Symlinks are followed: saving through `model.numatb -> ../shared/model.numatb` replaces the
//! link's target (the link stays a link) and keeps the backup next to the target.
//!
//! Targets that are not regular files ([`Target`]) are never replaced: `-` is standard output,
//! a character device or a FIFO (or a link to one) is written straight through (no temporary
//! file, rename or backup: `-o /dev/null` stays the system's `/dev/null`, a FIFO's reader gets
//! the bytes), and a block device, socket or other special file is refused.
use crate::error::{Error, Result};
use crate::load::matl_json::to_matl;
use crate::scene::Material;
use ssbh_data::matl_data::MatlData;
use ssbh_data::modl_data::ModlData;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What a path about to be written names (links followed).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// A regular file, or nothing yet: replaced atomically.
    File,
    /// `-`: standard output.
    Stdout,
    /// A character device or FIFO: written straight through, never replaced.
    Stream,
    /// A block device, socket or other special file: refused ([`Target::refusal`]).
    Special(&'static str),
}

impl Target {
    /// Cheap (one `stat`).
    pub fn of(path: &Path) -> Target {
        use crate::limits::FileKind;
        if path.as_os_str() == "-" {
            return Target::Stdout;
        }
        let Ok(meta) = std::fs::metadata(path) else {
            return Target::File;
        };
        match FileKind::of(&meta) {
            FileKind::Regular | FileKind::Folder => Target::File,
            FileKind::CharDevice | FileKind::Fifo => Target::Stream,
            kind => Target::Special(kind.describe()),
        }
    }

    /// Whether the target takes a byte stream rather than a file (standard output, a device,
    /// a FIFO): one output, not a folder or numbered files.
    pub fn is_stream(self) -> bool {
        matches!(self, Target::Stdout | Target::Stream)
    }

    /// Why the target is not written, for a refused one.
    pub fn refusal(self) -> Option<String> {
        match self {
            Target::Special(kind) => Some(format!(
                "is {kind}; only regular files, character devices, FIFOs and - (standard \
                 output) are written"
            )),
            _ => None,
        }
    }
}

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
/// a backup (exported JSON), synced to disk, with the replaced file's permissions.
pub fn replace_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_whole(path, bytes, None, Durability::ToDisk)
}

/// [`replace_atomic`] without the two fsyncs, for outputs that can be made again (rendered
/// images): a killed process still leaves the old file or the new one, never half of one (the
/// rename is atomic and the page cache outlives the process); only a power cut right after
/// could lose the new file. The fsyncs cost ≈10 ms an image here, a fifth of a 256² batch's
/// time per image.
pub fn replace_atomic_unsynced(path: &Path, bytes: &[u8]) -> Result<()> {
    write_whole(path, bytes, None, Durability::KillSafe)
}

#[derive(Clone, Copy, PartialEq)]
enum Durability {
    /// Survives a power cut: the file and its folder are fsynced.
    ToDisk,
    /// Survives a kill of the process only.
    KillSafe,
}

/// `bytes` as the whole of `path`, through a [`StreamingFile`] (`perms`: see
/// [`StreamingFile::open`]).
fn write_whole(
    path: &Path,
    bytes: &[u8],
    perms: Option<std::fs::Permissions>,
    sync: Durability,
) -> Result<()> {
    let mut file = StreamingFile::open(path, perms, sync)?;
    file.write_all(bytes)
        .map_err(|e| Error::file(path, format!("cannot write: {e}")))?;
    file.commit()
}

/// Writes `bytes` to `path` atomically (temp file + rename), keeping the original once as
/// `path.bak` (itself written atomically, with the original's permissions). A stream target
/// ([`Target`]) is written straight through, without a backup.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    if Target::of(path) != Target::File {
        return write_whole(path, bytes, None, Durability::ToDisk);
    }
    let path = resolve(path);
    let bak = backup_path(&path);
    if let (Ok(meta), false) = (std::fs::metadata(&path), bak.exists()) {
        let original = std::fs::read(&path).map_err(|e| Error::file(&path, e))?;
        // Saves report each file's problem as `Error::File` (see its doc), so the reason can be
        // re-worded for the backup.
        write_whole(
            &bak,
            &original,
            Some(meta.permissions()),
            Durability::ToDisk,
        )
        .map_err(|e| match e {
            Error::File { reason, .. } => {
                Error::file(&bak, format!("cannot keep the original: {reason}"))
            }
            other => other,
        })?;
    }
    write_whole(&path, bytes, None, Durability::ToDisk)
}

/// Saves materials to a `model.numatb` through ssbh_data, atomically. The file being replaced
/// (when readable) fixes each material's parameter order and the version, so untouched values
/// write back unchanged; `renames` (old, new label) finds a renamed material's original entry.
pub fn save_numatb(
    path: &Path,
    materials: &[Material],
    renames: &[(String, String)],
) -> Result<()> {
    // Only a regular file is read back (a FIFO would wait for a writer for ever).
    let original = if path.exists() && Target::of(path) == Target::File {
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
            format!("cannot read: {}", crate::error_text::one_line(&e)),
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

/// A file being written: every save and output goes through one. The bytes go to a temporary
/// file beside the target, renamed over it by [`StreamingFile::commit`] (fsynced first for a
/// save that must survive a power cut); dropped without a commit, the temporary file is
/// removed and the target untouched. A stream target ([`Target::Stdout`],
/// [`Target::Stream`]) is written straight through; a refused one is an error. Animations
/// stream their frames into one ([`StreamingFile::create`]) as they are rendered.
pub struct StreamingFile {
    sink: Sink,
    path: PathBuf,
    sync: Durability,
}

enum Sink {
    Temp {
        file: std::io::BufWriter<std::fs::File>,
        /// The name the file is renamed from. With `unnamed` it does not exist until
        /// [`StreamingFile::commit`] links the inode there.
        tmp: PathBuf,
        /// An O_TMPFILE inode (Linux): no directory entry while it is written, so a kill
        /// leaves nothing behind.
        unnamed: bool,
        perms: Option<std::fs::Permissions>,
        /// Set once renamed into place (or removed).
        done: bool,
    },
    Stream(std::io::BufWriter<std::fs::File>),
    Stdout(std::io::Stdout),
}

impl StreamingFile {
    /// Opens the temporary file (or the stream) for `path`, kill-safe as
    /// [`replace_atomic_unsynced`] is, with the replaced file's permissions.
    pub fn create(path: &Path) -> Result<StreamingFile> {
        StreamingFile::open(path, None, Durability::KillSafe)
    }

    /// `perms`: the new file's permissions (`None`: the replaced file's, when there is one).
    fn open(
        path: &Path,
        perms: Option<std::fs::Permissions>,
        sync: Durability,
    ) -> Result<StreamingFile> {
        let target = Target::of(path);
        if let Some(reason) = target.refusal() {
            return Err(Error::file(path, reason));
        }
        let sink = match target {
            Target::Stdout => Sink::Stdout(std::io::stdout()),
            // Opening a FIFO waits for its reader, as a shell redirection does.
            Target::Stream => std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map(|f| Sink::Stream(std::io::BufWriter::new(f)))
                .map_err(|e| Error::file(path, format!("cannot write: {e}")))?,
            _ => {
                let real = resolve(path);
                let perms =
                    perms.or_else(|| std::fs::metadata(&real).ok().map(|m| m.permissions()));
                let dir = parent_dir(&real);
                let name = real.file_name().unwrap_or_default().to_string_lossy();
                let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
                // Errors name the user's path, not the hidden temporary one.
                let (file, unnamed) = match unnamed_file(&dir) {
                    Some(f) => (f, true),
                    None => (
                        std::fs::File::create(&tmp).map_err(|e| {
                            Error::file(
                                path,
                                format!("cannot create a file in {}: {e}", dir.display()),
                            )
                        })?,
                        false,
                    ),
                };
                return Ok(StreamingFile {
                    sink: Sink::Temp {
                        file: std::io::BufWriter::new(file),
                        tmp,
                        unnamed,
                        perms,
                        done: false,
                    },
                    path: real,
                    sync,
                });
            }
        };
        Ok(StreamingFile {
            sink,
            path: path.to_path_buf(),
            sync,
        })
    }

    /// Flushes and puts the file in place (the rename), or flushes the stream.
    pub fn commit(mut self) -> Result<()> {
        let path = self.path.clone();
        let failed = |e: std::io::Error| Error::file(&path, format!("cannot write: {e}"));
        match &mut self.sink {
            Sink::Temp {
                file,
                tmp,
                unnamed,
                perms,
                done,
            } => {
                file.flush().map_err(failed)?;
                if let Some(p) = perms {
                    file.get_ref().set_permissions(p.clone()).map_err(failed)?;
                }
                if self.sync == Durability::ToDisk {
                    file.get_ref().sync_all().map_err(failed)?;
                }
                if *unnamed {
                    // The name exists only for the rename that follows (microseconds).
                    name_unnamed(file.get_mut(), tmp).map_err(failed)?;
                    *unnamed = false;
                }
                std::fs::rename(&*tmp, &path)
                    .map_err(|e| Error::file(&path, format!("cannot replace the file: {e}")))?;
                *done = true;
                if self.sync == Durability::ToDisk {
                    sync_dir(&parent_dir(&path));
                }
                Ok(())
            }
            Sink::Stream(f) => f.flush().map_err(failed),
            Sink::Stdout(out) => out.flush().map_err(failed),
        }
    }
}

impl Write for StreamingFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.sink {
            Sink::Temp { file, .. } => file.write(buf),
            Sink::Stream(f) => f.write(buf),
            Sink::Stdout(out) => out.write(buf),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Temp { file, .. } => file.flush(),
            Sink::Stream(f) => f.flush(),
            Sink::Stdout(out) => out.flush(),
        }
    }
}

impl Drop for StreamingFile {
    fn drop(&mut self) {
        if let Sink::Temp {
            tmp, done, unnamed, ..
        } = &self.sink
        {
            // An unnamed inode goes with its last descriptor.
            if !*done && !*unnamed {
                let _ = std::fs::remove_file(tmp);
            }
        }
    }
}

/// An O_TMPFILE file in `dir` (Linux): `None` where the file system or kernel has none.
#[cfg(target_os = "linux")]
fn unnamed_file(dir: &Path) -> Option<std::fs::File> {
    use rustix::fs::{openat, Mode, OFlags, CWD};
    // Read-write: the fallback of `name_unnamed` reads the bytes back.
    let flags = OFlags::TMPFILE | OFlags::RDWR | OFlags::CLOEXEC;
    openat(CWD, dir, flags, Mode::from_raw_mode(0o644))
        .ok()
        .map(std::fs::File::from)
}

#[cfg(not(target_os = "linux"))]
fn unnamed_file(_dir: &Path) -> Option<std::fs::File> {
    None
}

/// Gives the O_TMPFILE inode of `file` the name `tmp` (a link through /proc/self/fd); where
/// that is not possible (no /proc), copies its bytes into a new file of that name.
#[cfg(target_os = "linux")]
fn name_unnamed(file: &mut std::fs::File, tmp: &Path) -> std::io::Result<()> {
    use rustix::fs::{linkat, AtFlags, CWD};
    use std::os::fd::AsRawFd;
    let proc = format!("/proc/self/fd/{}", file.as_raw_fd());
    if linkat(CWD, proc.as_str(), CWD, tmp, AtFlags::SYMLINK_FOLLOW).is_ok() {
        return Ok(());
    }
    copy_to_named(file, tmp)
}

#[cfg(not(target_os = "linux"))]
fn name_unnamed(file: &mut std::fs::File, tmp: &Path) -> std::io::Result<()> {
    copy_to_named(file, tmp)
}

/// The fallback of [`name_unnamed`]: the bytes written so far, into `tmp`.
fn copy_to_named(file: &mut std::fs::File, tmp: &Path) -> std::io::Result<()> {
    use std::io::Seek;
    file.seek(std::io::SeekFrom::Start(0))?;
    let mut out = std::fs::File::create(tmp)?;
    std::io::copy(file, &mut out)?;
    out.set_permissions(file.metadata()?.permissions())
}
