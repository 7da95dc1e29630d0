//! The output contract of `render`:
//! - one input (a model file, a model folder, or none: the demo) and `-o` with an image
//!   extension (`.png`, `.jpg`, `.jpeg`) → that file;
//! - otherwise `-o` is a directory (created if needed) and each model becomes
//!   `DIR/<name>.png` ([`super::output_name`]);
//! - refused (exit 2) before any work: an image name for several models or a search
//!   directory, and a name with another extension (`-o out.bmp`, `-o thumbs.v2`: add a
//!   trailing `/` to mean a directory). An existing directory is always a directory.
//!
//! Images are written atomically (temporary file in the same folder + rename), so a kill
//! leaves no half-written file. JPEG has no alpha: a transparent background turns black.
use super::error::CliError;
use std::path::{Path, PathBuf};

const IMAGE_EXTENSIONS: [&str; 3] = ["png", "jpg", "jpeg"];

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Output {
    File(PathBuf),
    Dir(PathBuf),
}

fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// What `-o` means for these inputs; `single` = exactly one model (or the demo).
pub fn resolve(output: &Path, single: bool) -> Result<Output, CliError> {
    let refuse = |reason: String| CliError::Output {
        path: output.to_path_buf(),
        reason,
    };
    let trailing_slash = output
        .as_os_str()
        .to_string_lossy()
        .ends_with(std::path::MAIN_SEPARATOR);
    if output.is_dir() || trailing_slash {
        return Ok(Output::Dir(output.to_path_buf()));
    }
    match extension(output) {
        None => Ok(Output::Dir(output.to_path_buf())),
        Some(e) if IMAGE_EXTENSIONS.contains(&e.as_str()) => {
            if single {
                Ok(Output::File(output.to_path_buf()))
            } else {
                Err(refuse(
                    "names one image, but several models are rendered; pass a directory \
                     (e.g. -o thumbs/)"
                        .to_string(),
                ))
            }
        }
        Some(e) => Err(refuse(format!(
            ".{e} is not an image type this tool writes (.png, .jpg); for a directory add a \
             trailing slash"
        ))),
    }
}

/// Encodes `img` for `path`'s extension (PNG unless `.jpg`/`.jpeg`) and writes it atomically
/// (kill-safe, not fsynced: an image can be rendered again), creating the folder first.
pub fn write_image(img: &image::RgbaImage, path: &Path) -> crate::Result<()> {
    use crate::error::Error;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::file(dir, e))?;
    }
    let mut bytes = std::io::Cursor::new(Vec::new());
    let encoded = match extension(path).as_deref() {
        Some("jpg" | "jpeg") => image::DynamicImage::ImageRgba8(img.clone())
            .to_rgb8()
            .write_to(&mut bytes, image::ImageFormat::Jpeg),
        _ => img.write_to(&mut bytes, image::ImageFormat::Png),
    };
    encoded.map_err(|e| Error::file(path, e))?;
    crate::load::save::replace_atomic_unsynced(path, &bytes.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_model_and_an_image_name_is_a_file_otherwise_a_directory() {
        let p = |s: &str| PathBuf::from(s);
        assert_eq!(
            resolve(&p("a/b/c.png"), true).ok(),
            Some(Output::File(p("a/b/c.png")))
        );
        assert_eq!(
            resolve(&p("x.JPG"), true).ok(),
            Some(Output::File(p("x.JPG")))
        );
        assert_eq!(
            resolve(&p("thumbs"), true).ok(),
            Some(Output::Dir(p("thumbs")))
        );
        assert_eq!(
            resolve(&p("thumbs"), false).ok(),
            Some(Output::Dir(p("thumbs")))
        );
        assert_eq!(
            resolve(&p("t.v2/"), false).ok(),
            Some(Output::Dir(p("t.v2/")))
        );
        for (o, single) in [("x.png", false), ("x.bmp", true), ("t.v2", false)] {
            let e = resolve(&p(o), single).expect_err(o);
            assert_eq!(e.exit_code(), 2, "{o}");
        }
    }
}
