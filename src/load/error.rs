//! Why a model could not be loaded. Every variant names the file; the message is one line
//! (parsers such as binrw print many-line, coloured traces: [`crate::error_text::one_line`] keeps the first
//! line without colour, the full text goes to the debug log, shown with `-v`).
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("{}: no such file or directory", path.display())]
    NotFound { path: PathBuf },
    /// Not a regular file, or over its format's size cap ([`crate::limits`]).
    #[error(transparent)]
    Input(crate::limits::InputError),
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{}: unsupported file type (expected .gltf, .glb or a model folder holding model.numshb)", path.display())]
    Unsupported { path: PathBuf },
    #[error("{}: not a model folder: {reason}", path.display())]
    NotModelFolder { path: PathBuf, reason: String },
    #[error("{}: not a valid glTF: {}", path.display(), crate::error_text::one_line(source))]
    Gltf {
        path: PathBuf,
        #[source]
        source: gltf::Error,
    },
    /// The file parsed but its content breaks a rule (an accessor of the wrong type, a cycle).
    #[error("{}: {reason}", path.display())]
    Invalid { path: PathBuf, reason: String },
    /// Loaded, but nothing the user asked for would be drawn.
    #[error("{}: nothing to draw: {reason}", path.display())]
    NothingToDraw { path: PathBuf, reason: String },
    #[error("{}: not a directory (expected a stage's render folder)", path.display())]
    NotStageFolder { path: PathBuf },
    /// Data built into the program (the stage cube, the sample folder's textures) that could not
    /// be decoded or encoded: a broken build, not the user's input.
    #[error("built-in {what}: {source}")]
    Builtin {
        what: String,
        #[source]
        source: super::texture_error::TextureError,
    },
    /// A texture file (nutexb, LUT, environment image) that cannot be used.
    #[error("{}: {source}", path.display())]
    Texture {
        path: PathBuf,
        #[source]
        source: super::texture_error::TextureError,
    },
    /// A bug in a loader or a crate it uses, caught so that one input cannot stop a batch.
    #[error("{}: internal error while {stage} ({message}); please report it with this file", path.display())]
    Panic {
        path: PathBuf,
        stage: &'static str,
        message: String,
    },
}

impl LoadError {
    pub fn io(path: &Path) -> impl FnOnce(std::io::Error) -> LoadError + '_ {
        move |source| {
            if source.kind() == std::io::ErrorKind::NotFound {
                LoadError::NotFound {
                    path: path.to_path_buf(),
                }
            } else {
                LoadError::Io {
                    path: path.to_path_buf(),
                    source,
                }
            }
        }
    }

    /// For `map_err`: `source` is the texture file `path`'s error.
    pub fn texture<E: Into<super::texture_error::TextureError>>(
        path: &Path,
    ) -> impl FnOnce(E) -> LoadError + '_ {
        move |source| LoadError::Texture {
            path: path.to_path_buf(),
            source: source.into(),
        }
    }

    pub fn invalid(path: &Path, reason: impl std::fmt::Display) -> LoadError {
        LoadError::Invalid {
            path: path.to_path_buf(),
            reason: reason.to_string(),
        }
    }

    /// The file the error is about (empty for built-in data).
    pub fn path(&self) -> &Path {
        match self {
            LoadError::Builtin { .. } => Path::new(""),
            LoadError::Input(e) => &e.path,
            LoadError::NotFound { path }
            | LoadError::Io { path, .. }
            | LoadError::Unsupported { path }
            | LoadError::NotModelFolder { path, .. }
            | LoadError::Gltf { path, .. }
            | LoadError::Invalid { path, .. }
            | LoadError::NothingToDraw { path, .. }
            | LoadError::Texture { path, .. }
            | LoadError::NotStageFolder { path }
            | LoadError::Panic { path, .. } => path,
        }
    }
}

/// A caught panic's message.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f`, turning a panic into [`LoadError::Panic`] for `path`: the last line of defence so
/// that a bug on one input is that input's error and a batch goes on.
pub fn catch_panic<T>(
    path: &Path,
    stage: &'static str,
    f: impl FnOnce() -> crate::Result<T>,
) -> crate::Result<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => Err(LoadError::Panic {
            path: path.to_path_buf(),
            stage,
            message: crate::error_text::one_line(&panic_message(payload.as_ref())),
        }
        .into()),
    }
}

impl From<crate::limits::InputError> for LoadError {
    /// A missing file stays [`LoadError::NotFound`]; the rest is [`LoadError::Input`].
    fn from(e: crate::limits::InputError) -> Self {
        if e.missing {
            LoadError::NotFound { path: e.path }
        } else {
            LoadError::Input(e)
        }
    }
}

impl From<crate::limits::InputError> for crate::Error {
    fn from(e: crate::limits::InputError) -> Self {
        crate::Error::Load(e.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_the_inputs_error() {
        let e = catch_panic::<()>(Path::new("m.glb"), "loading", || panic!("boom"))
            .expect_err("panic caught");
        let text = e.to_string();
        assert!(text.contains("m.glb") && text.contains("boom"), "{text}");
    }
}
