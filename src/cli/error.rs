//! Errors of the command line itself. Each knows its exit code: 2 for arguments that cannot
//! work and for a missing GPU (nothing was tried), 1 for inputs that failed.
use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// `-o` cannot mean what the inputs need (one image for many models, an unknown extension).
    #[error("-o {}: {reason}", path.display())]
    Output { path: PathBuf, reason: String },
    /// The inputs named exist but hold no model.
    #[error("{}: no models found (.gltf, .glb or model folders holding model.numshb)", path.display())]
    NoModels { path: PathBuf },
    #[error("--manifest {}: {source}", path.display())]
    Manifest {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// `--shader-dir` holds shaders that do not validate or do not fit the renderer.
    // The diagnostics start "error: …" themselves: the header line only counts them.
    #[error("--shader-dir {}: {} shader error(s)\n{source}", path.display(), source.0.len())]
    Shaders {
        path: PathBuf,
        #[source]
        source: crate::validate::shaders::ShaderErrors,
    },
    /// `--stage-light N` / `--stage-light-color N` for a light the stage does not have.
    #[error("--stage-light {index}: the stage has {count} stage light(s) (LightStg0..), so there is no LightStg{index}")]
    StageLight { index: usize, count: usize },
    #[error(transparent)]
    Lib(#[from] crate::Error),
}

impl CliError {
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Output { .. } | CliError::StageLight { .. } => 2,
            CliError::Lib(
                crate::Error::NoAdapter { .. }
                | crate::Error::UnusableBackend { .. }
                | crate::Error::Device(_),
            ) => 2,
            _ => 1,
        }
    }
}
