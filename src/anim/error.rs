//! Errors of the animation code. Each names what is broken (file, track, bone or mesh) so the
//! CLI and the viewer can report it and fall back to the bind pose instead of failing silently.
use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum AnimError {
    /// ssbh_data could not read the file (missing, truncated, unsupported version...).
    #[error("{}: cannot read the animation: {reason}", path.display())]
    Read { path: PathBuf, reason: String },

    /// Not a regular file, or over the size cap ([`crate::limits::ANIMATION`]).
    #[error(transparent)]
    Input(#[from] crate::limits::InputError),

    #[error("the final frame index {0} is not a finite number at least 0")]
    BadFinalFrame(f32),

    /// An error of the file's content ([`crate::anim::Animation::from_file`]), with the file.
    #[error("{}: {source}", path.display())]
    InFile {
        path: PathBuf,
        source: Box<AnimError>,
    },

    #[error("track {node}/{track} ({group} group) has no key frames")]
    EmptyTrack {
        group: &'static str,
        node: String,
        track: String,
    },

    /// A group holds values of a type its tracks cannot have (a visibility track of floats).
    #[error("track {node}/{track} ({group} group) holds {found} values, expected {expected}")]
    WrongValueType {
        group: &'static str,
        node: String,
        track: String,
        found: &'static str,
        expected: &'static str,
    },

    /// NaN or infinity would poison every matrix below the bone, so it is refused up front.
    #[error("track {node}/{track} ({group} group) has a value that is not a finite number at frame {frame}")]
    NonFinite {
        group: &'static str,
        node: String,
        track: String,
        frame: usize,
    },

    #[error("bone {bone} (index {index}) names parent index {parent}, but the skeleton has {count} bones")]
    BadParent {
        bone: String,
        index: usize,
        parent: usize,
        count: usize,
    },

    #[error("bone {bone} is its own ancestor (a cycle in the skeleton's parent indices)")]
    ParentCycle { bone: String },

    #[error("mesh {mesh}: the influence of bone {bone} names vertex {vertex}, but the mesh has {count} vertices")]
    InfluenceVertex {
        mesh: String,
        bone: String,
        vertex: u32,
        count: usize,
    },

    #[error("mesh {mesh}: the influence of bone {bone} on vertex {vertex} has a weight that is not a finite number")]
    BadWeight {
        mesh: String,
        bone: String,
        vertex: u32,
    },

    #[error("mesh {mesh}: {attribute} has {found} values for {count} vertices")]
    AttributeLength {
        mesh: String,
        attribute: &'static str,
        found: usize,
        count: usize,
    },
}
