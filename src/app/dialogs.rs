//! File dialogs behind a trait: the window asks rfd (the platform's native dialogs); tests and
//! scripts answer with paths of their own, so every menu path that needs a file is driven
//! through the UI without a dialog on screen.
use std::path::PathBuf;

pub trait Dialogs {
    /// glTF files to open (`None`: cancelled).
    fn open_files(&self) -> Option<Vec<PathBuf>>;
    /// A model folder (or a folder of them) to open.
    fn open_folder(&self) -> Option<PathBuf>;
    /// One file to read (a LUT): `kind` names it, `extensions` filter the list.
    fn open_file(&self, kind: &str, extensions: &[&str]) -> Option<PathBuf>;
    /// Where to write a new file: `kind` names it ("PNG"), `extension` filters the list and
    /// `name` is the suggested file name.
    fn save_file(&self, kind: &str, extension: &str, name: &str) -> Option<PathBuf>;
}

/// The platform's dialogs (rfd). Each call blocks the window until answered, as native modal
/// dialogs do.
pub struct RfdDialogs;

impl Dialogs for RfdDialogs {
    fn open_files(&self) -> Option<Vec<PathBuf>> {
        rfd::FileDialog::new()
            .add_filter("glTF", &["gltf", "glb"])
            .pick_files()
    }

    fn open_folder(&self) -> Option<PathBuf> {
        rfd::FileDialog::new().pick_folder()
    }

    fn open_file(&self, kind: &str, extensions: &[&str]) -> Option<PathBuf> {
        rfd::FileDialog::new()
            .add_filter(kind, extensions)
            .pick_file()
    }

    fn save_file(&self, kind: &str, extension: &str, name: &str) -> Option<PathBuf> {
        rfd::FileDialog::new()
            .add_filter(kind, &[extension])
            .set_file_name(name)
            .save_file()
    }
}
