//! What goes wrong in the viewer itself (saving, screenshots, presets); errors from loading,
//! the GPU or rendering keep their own types and reach the status line through `crate::Error`.
use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum AppError {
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
