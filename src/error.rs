//! Errors the library reports. Every error that comes from user data names the file and the reason.
//!
//! Each subsystem has its own enum with typed causes, defined next to its code; `Error` wraps
//! each one transparently (one line per subsystem), so `?` lifts them and the message is the
//! subsystem's own. Only the library's subsystems: the front ends' errors (`app::AppError`,
//! `cli::CliError`) wrap this one, not the other way round.
use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    #[error(transparent)]
    Render(#[from] crate::render::RenderError),
    #[error(transparent)]
    Anim(#[from] crate::anim::AnimError),
    /// A file's error whose cause is only text: ssbh_data's readers return a `Box<dyn Error>`
    /// that is not `Send` (kept as its one-line message), and the model folder, its check report
    /// and saves list every file's problem this way, ssbh files and textures alike. Causes with
    /// a type of their own use their subsystem's enum (`LoadError`, `TextureError`, ...).
    #[error("{path}: {reason}")]
    File { path: PathBuf, reason: String },
    #[error("no Vulkan adapter found{detail}.\n  fix: install a Vulkan driver, e.g. on Debian/Ubuntu `sudo apt-get install mesa-vulkan-drivers` (software lavapipe),\n       or pick another backend/adapter with WGPU_BACKEND / WGPU_ADAPTER_NAME")]
    NoAdapter { detail: String },
    /// `WGPU_BACKEND` picked a backend the renderer cannot run on (OpenGL): the fix is the
    /// variable, not a driver.
    #[error("WGPU_BACKEND picked the OpenGL adapter {adapter}, and the renderer needs Vulkan, Metal or DX12.\n  fix: unset WGPU_BACKEND (or set it to vulkan)")]
    UnusableBackend { adapter: String },
    #[error("could not create the GPU device: {0}")]
    Device(String),
    #[error("GPU validation error: {0}")]
    Validation(String),
    #[error(transparent)]
    Load(#[from] crate::load::LoadError),
}

impl Error {
    pub fn file(path: impl Into<PathBuf>, reason: impl std::fmt::Display) -> Self {
        Error::File {
            path: path.into(),
            reason: reason.to_string(),
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
