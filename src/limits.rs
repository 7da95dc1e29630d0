//! What an input file may be before it is read: a regular file (a device, FIFO or socket
//! where a file is expected would be read for ever or block), and no larger than its format's
//! cap, so `--anim /dev/zero` or a mistyped multi-gigabyte path is refused in a line instead of
//! growing the process past its memory. The caps are far above anything the game ships (its
//! largest animations are a few MB, material files tens of KB) and written in the README.
//!
//! A leaf module (std only): `load`, `anim` and the front ends all read through it.
use std::io::Read;
use std::path::{Path, PathBuf};

/// An input refused before (or while) it is read, with the file.
#[derive(Debug, thiserror::Error)]
#[error("{}: {reason}", path.display())]
pub struct InputError {
    pub path: PathBuf,
    pub reason: String,
    /// The file does not exist (callers keep their typed "not found").
    pub missing: bool,
}

impl InputError {
    fn new(path: &Path, reason: impl Into<String>) -> Self {
        InputError {
            path: path.to_path_buf(),
            reason: reason.into(),
            missing: false,
        }
    }

    fn io(path: &Path) -> impl FnOnce(std::io::Error) -> InputError + '_ {
        move |e| match e.kind() {
            std::io::ErrorKind::NotFound => InputError {
                missing: true,
                ..InputError::new(path, "no such file or directory")
            },
            // ENAMETOOLONG: "no such file" would send the user looking for a typo.
            std::io::ErrorKind::InvalidFilename => InputError::new(path, too_long(path)),
            _ => InputError::new(path, format!("cannot read: {e}")),
        }
    }
}

/// What the system allows of a path (Linux: `PATH_MAX` and `NAME_MAX`).
const PATH_MAX: usize = 4096;
const NAME_MAX: usize = 255;

/// Why a path the system refused as a name is refused, with its lengths.
fn too_long(path: &Path) -> String {
    let total = path.as_os_str().len();
    let longest = path
        .components()
        .map(|c| c.as_os_str().len())
        .max()
        .unwrap_or(0);
    format!(
        "the path is too long for this system ({total} bytes, its longest name {longest}; \
         the limits are {PATH_MAX} bytes and {NAME_MAX} a name)"
    )
}

/// `stat` of an input the user named (links followed), with the reasons [`Limit::check`]
/// gives: a missing file is `missing`, an over-long path says so. Cheap.
pub fn metadata(path: &Path) -> Result<std::fs::Metadata, InputError> {
    std::fs::metadata(path).map_err(InputError::io(path))
}

/// A format's size cap.
#[derive(Debug, Clone, Copy)]
pub struct Limit {
    /// What the file is, for the message ("an animation (.nuanmb)").
    pub what: &'static str,
    pub bytes: u64,
}

const MIB: u64 = 1 << 20;

const fn mib(what: &'static str, mib: u64) -> Limit {
    Limit {
        what,
        bytes: mib * MIB,
    }
}

/// `.nuanmb`: the game's longest motions are a few MB.
pub const ANIMATION: Limit = mib("an animation (.nuanmb)", 256);
/// ssbh_data_json material files (`--materials`, `matl import`).
pub const MATERIAL_JSON: Limit = mib("a material JSON file", 64);
/// `model.numatb` (`matl export`).
pub const NUMATB: Limit = mib("a material file (.numatb)", 64);
/// `.cube` colour-grading LUTs (a 65³ table is ≈ 8 MB of text).
pub const CUBE_LUT: Limit = mib("a .cube LUT", 64);
/// A texture (`.nutexb`): a 4096² RGBA8 texture with its mips is 90 MB.
pub const TEXTURE: Limit = mib("a texture (.nutexb)", 1024);
/// An image read by the image crate (a LUT strip, an environment panorama).
pub const IMAGE: Limit = mib("an image", 1024);
/// A `.gltf` or `.glb` file (its external buffers are read by the gltf crate).
pub const GLTF: Limit = mib("a glTF file", 2048);
/// Each file of a model folder (numshb, numdlb, numatb, nusktb, …).
pub const MODEL_FILE: Limit = mib("a model folder file", 1024);
/// A WGSL file of `--shader-dir`.
pub const WGSL: Limit = mib("a WGSL file", 4);
/// The viewer's `presets.json`.
pub const PRESETS: Limit = mib("a presets file", 16);

impl Limit {
    /// Cheap (one `stat`): refuses a non-regular file or one over the cap, naming the file.
    pub fn check(self, path: &Path) -> Result<u64, InputError> {
        let meta = metadata(path)?;
        let kind = FileKind::of(&meta);
        if kind != FileKind::Regular {
            return Err(InputError::new(
                path,
                format!(
                    "is not a regular file ({}); {} is read from a file",
                    kind.describe(),
                    self.what
                ),
            ));
        }
        if meta.len() > self.bytes {
            return Err(self.too_large(path, meta.len()));
        }
        Ok(meta.len())
    }

    /// Reads the file whole after [`Limit::check`], never more than the cap (a file that grows
    /// while it is read, or one that reports no size, stops there and is refused).
    pub fn read(self, path: &Path) -> Result<Vec<u8>, InputError> {
        let size = self.check(path)?;
        let file = std::fs::File::open(path).map_err(InputError::io(path))?;
        let mut bytes = Vec::with_capacity(size as usize);
        file.take(self.bytes + 1)
            .read_to_end(&mut bytes)
            .map_err(InputError::io(path))?;
        if bytes.len() as u64 > self.bytes {
            return Err(self.too_large(path, bytes.len() as u64));
        }
        Ok(bytes)
    }

    /// [`Limit::read`] as UTF-8 text.
    pub fn read_text(self, path: &Path) -> Result<String, InputError> {
        let bytes = self.read(path)?;
        String::from_utf8(bytes).map_err(|e| {
            InputError::new(
                path,
                format!(
                    "is not UTF-8 text (bad byte at {})",
                    e.utf8_error().valid_up_to()
                ),
            )
        })
    }

    fn too_large(self, path: &Path, len: u64) -> InputError {
        InputError::new(
            path,
            format!(
                "is {:.1} MiB; {} over {} MiB is refused (see README, \"Input limits\")",
                len as f64 / MIB as f64,
                self.what,
                self.bytes / MIB
            ),
        )
    }
}

/// What a path names (links followed): the one classification both the readers here and the
/// writers (`load::save::Target`) go by.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    Regular,
    Folder,
    CharDevice,
    BlockDevice,
    Fifo,
    Socket,
    Other,
}

impl FileKind {
    pub fn of(meta: &std::fs::Metadata) -> FileKind {
        let t = meta.file_type();
        if t.is_file() {
            return FileKind::Regular;
        }
        if t.is_dir() {
            return FileKind::Folder;
        }
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            if t.is_char_device() {
                return FileKind::CharDevice;
            }
            if t.is_block_device() {
                return FileKind::BlockDevice;
            }
            if t.is_fifo() {
                return FileKind::Fifo;
            }
            if t.is_socket() {
                return FileKind::Socket;
            }
        }
        FileKind::Other
    }

    /// "a character device", for messages.
    pub fn describe(self) -> &'static str {
        match self {
            FileKind::Regular => "a regular file",
            FileKind::Folder => "a folder",
            FileKind::CharDevice => "a character device",
            FileKind::BlockDevice => "a block device",
            FileKind::Fifo => "a FIFO",
            FileKind::Socket => "a socket",
            FileKind::Other => "a special file",
        }
    }
}

/// At most `max` characters of `text` (on a char boundary), with "…" when cut: what an error
/// message quotes of a bad value.
pub fn excerpt(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        Some((i, _)) => format!("{}…", &text[..i]),
        None => text.to_string(),
    }
}
