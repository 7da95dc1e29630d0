//! What goes wrong in the viewer itself (saving, screenshots, presets), and the library's
//! errors (loading, the GPU, rendering) as [`AppError::Lib`]: the viewer's error wraps the
//! library's, so the library does not know the viewer.
use std::path::PathBuf;

/// The viewer's results.
pub type Result<T, E = AppError> = std::result::Result<T, E>;

#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// An error of the library (loading, the GPU, rendering, saving files).
    #[error(transparent)]
    Lib(#[from] crate::Error),
    #[error("no open document number {0}")]
    NoDocument(usize),
    #[error("save cancelled")]
    SaveCancelled,
    #[error("the saver wrote no file")]
    NothingWritten,
    #[error("{0}: missing: a renamed material needs the mesh assignments to follow")]
    RenameWithoutMeshes(PathBuf),
    #[error("material labels can be renamed only in a model folder (model.numdlb)")]
    RenameNeedsModelFolder,
    #[error("nothing to screenshot")]
    NothingToScreenshot,
    #[error("screenshot: {len} bytes for a {width}×{height} image")]
    ScreenshotSize {
        width: usize,
        height: usize,
        len: usize,
    },
    #[error("{path}: {source}")]
    Image {
        path: PathBuf,
        #[source]
        source: image::ImageError,
    },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: not a presets file: {source}")]
    Presets {
        path: PathBuf,
        #[source]
        source: serde_json::Error,
    },
}
