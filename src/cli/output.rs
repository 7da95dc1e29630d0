//! The output contract of `render`:
//! - one input (a model file, a model folder, or none: the demo) and `-o` with an image
//!   extension (`.png`, `.jpg`, `.jpeg`) → that file;
//! - otherwise `-o` is a directory (created if needed) and each model becomes
//!   `DIR/<name>.png` ([`super::output_name`]);
//! - refused (exit 2) before any work: an image name for several models or a search
//!   directory, and a name with another extension (`-o out.bmp`, `-o thumbs.v2`: add a
//!   trailing `/` to mean a directory). An existing directory is always a directory.
//!
//! - `-` (standard output), a character device or a FIFO takes one image (PNG unless the name
//!   ends in `.jpg`), written straight through; a block device or socket is refused (exit 2).
//!
//! Images are written atomically (temporary file in the same folder + rename), so a kill
//! leaves no half-written file; a stream target is never replaced ([`crate::load::save`]).
//! JPEG has no alpha: a transparent background turns black.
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
    resolve_for(output, single, &IMAGE_EXTENSIONS)
}

/// [`resolve`] for outputs of other file types (`--gif`: `gif`; `--apng`: `png`, `apng`).
pub fn resolve_for(output: &Path, single: bool, extensions: &[&str]) -> Result<Output, CliError> {
    let refuse = |reason: String| CliError::Output {
        path: output.to_path_buf(),
        reason,
    };
    let target = crate::load::save::Target::of(output);
    if let Some(reason) = target.refusal() {
        return Err(refuse(reason));
    }
    if target.is_stream() {
        return if single {
            Ok(Output::File(output.to_path_buf()))
        } else {
            Err(refuse(
                "is a stream (standard output, a device or a FIFO) and takes one image, but \
                 several models are rendered; pass a directory (e.g. -o thumbs/)"
                    .to_string(),
            ))
        };
    }
    let trailing_slash = output
        .as_os_str()
        .to_string_lossy()
        .ends_with(std::path::MAIN_SEPARATOR);
    if output.is_dir() || trailing_slash {
        return Ok(Output::Dir(output.to_path_buf()));
    }
    // An existing file is not a folder to render into, whatever its name.
    if output.is_file() && extension(output).is_none() {
        return Err(refuse(format!(
            "is an existing file without an image extension (.{}); name a new folder or a \
             file ending in one of them",
            extensions.join(", .")
        )));
    }
    match extension(output) {
        None => Ok(Output::Dir(output.to_path_buf())),
        Some(e) if extensions.contains(&e.as_str()) => {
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
            ".{e} is not a file type this output takes (.{}); for a directory add a trailing \
             slash",
            extensions.join(", .")
        ))),
    }
}

/// Encodes `img` for `path`'s extension (PNG unless `.jpg`/`.jpeg`) and writes it atomically
/// (kill-safe, not fsynced: an image can be rendered again), creating the folder first.
pub fn write_image(img: &image::RgbaImage, path: &Path) -> crate::Result<()> {
    use crate::error::Error;
    create_parent(path)?;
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

/// What the renderer hands the writer next ([`write_sequence`]).
pub enum Next {
    Frame(image::RgbaImage),
    /// The job's last frame was sent.
    End,
    /// The job failed while rendering: nothing more comes, and nothing half-made is kept.
    Abort,
}

/// How one job's frames become files.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SequenceFiles {
    /// One image at the job's path.
    One,
    /// `NAME_0000.png`, `NAME_0001.png`, … ([`super::anim_opt::numbered`]).
    Numbered,
    Gif,
    Apng,
}

/// How [`write_sequence`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Finished {
    Written,
    /// [`Next::Abort`] came: a GIF/APNG in the making is removed; numbered images already
    /// written stay (each is a whole frame).
    Aborted,
}

/// Writes one job's `count` frames to `path` as they come from `next`: each numbered image
/// when it arrives (atomically), GIF/APNG frames straight into the encoder and a temporary
/// file renamed into place at the end, so memory does not grow with the frame count and a
/// kill leaves whole files only. GIF keeps 256 colours a frame and 1-bit transparency (the
/// `gif` crate's quantiser); APNG is lossless RGBA. On an error the caller drains the rest of
/// the job's frames.
pub fn write_sequence(
    files: SequenceFiles,
    path: &Path,
    count: usize,
    fps: f32,
    next: &mut dyn FnMut() -> Next,
) -> crate::Result<Finished> {
    match files {
        SequenceFiles::One | SequenceFiles::Numbered => {
            let mut index = 0;
            loop {
                match next() {
                    Next::Frame(img) => {
                        let out = match files {
                            SequenceFiles::Numbered => super::anim_opt::numbered(path, index),
                            _ if index == 0 => path.to_path_buf(),
                            // One image asked for: later frames have nowhere to go.
                            _ => continue,
                        };
                        write_image(&img, &out)?;
                        index += 1;
                    }
                    Next::End => return Ok(Finished::Written),
                    Next::Abort => return Ok(Finished::Aborted),
                }
            }
        }
        SequenceFiles::Gif | SequenceFiles::Apng => {
            create_parent(path)?;
            let mut file = crate::load::save::StreamingFile::create(path)?;
            let encoded = if files == SequenceFiles::Gif {
                stream_gif(&mut file, fps, next)
            } else {
                stream_apng(&mut file, count, fps, next)
            };
            match encoded.map_err(|e| crate::error::Error::file(path, e))? {
                Finished::Written => file.commit().map(|()| Finished::Written),
                // Dropping the file removes the temporary one.
                Finished::Aborted => Ok(Finished::Aborted),
            }
        }
    }
}

/// Creates the folder `path` goes into, when it has one.
fn create_parent(path: &Path) -> crate::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| crate::error::Error::file(dir, e))?;
    }
    Ok(())
}

fn stream_gif(
    out: &mut dyn std::io::Write,
    fps: f32,
    next: &mut dyn FnMut() -> Next,
) -> Result<Finished, String> {
    let mut encoder = image::codecs::gif::GifEncoder::new_with_speed(out, 10);
    encoder
        .set_repeat(image::codecs::gif::Repeat::Infinite)
        .map_err(|e| e.to_string())?;
    // GIF delays are in hundredths of a second: 60 fps rounds to 2/100 s (50 fps), the
    // closest a GIF can play.
    // (image would truncate 16.7 ms to 1/100 s, i.e. 100 fps: round to whole hundredths.)
    let hundredths = (100.0 / fps).round().max(1.0) as u32;
    let delay = image::Delay::from_numer_denom_ms(hundredths * 10, 1);
    loop {
        match next() {
            Next::Frame(f) => encoder
                .encode_frame(image::Frame::from_parts(f, 0, 0, delay))
                .map_err(|e| e.to_string())?,
            // Dropping the encoder writes the GIF trailer.
            Next::End => return Ok(Finished::Written),
            Next::Abort => return Ok(Finished::Aborted),
        }
    }
}

fn stream_apng(
    out: &mut dyn std::io::Write,
    count: usize,
    fps: f32,
    next: &mut dyn FnMut() -> Next,
) -> Result<Finished, String> {
    let first = match next() {
        Next::Frame(f) => f,
        Next::End => return Err("no frames to write".to_string()),
        Next::Abort => return Ok(Finished::Aborted),
    };
    let mut encoder = png::Encoder::new(out, first.width(), first.height());
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    // APNG declares its frame count up front: the caller sends exactly `count` frames.
    let frames = u32::try_from(count).map_err(|_| format!("{count} frames are too many"))?;
    encoder
        .set_animated(frames.max(1), 0)
        .map_err(|e| e.to_string())?;
    // The delay is num/den seconds: 1/fps exactly for whole fps (at most 1000, a u16),
    // else to a hundredth of a frame.
    let (num, den) = if fps.fract() == 0.0 {
        (1, fps as u16)
    } else if fps * 100.0 <= f32::from(u16::MAX) {
        (100, (fps * 100.0).round() as u16)
    } else {
        (1, fps.round() as u16)
    };
    encoder
        .set_frame_delay(num, den.max(1))
        .map_err(|e| e.to_string())?;
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer
        .write_image_data(first.as_raw())
        .map_err(|e| e.to_string())?;
    drop(first);
    loop {
        match next() {
            Next::Frame(f) => writer
                .write_image_data(f.as_raw())
                .map_err(|e| e.to_string())?,
            Next::End => break,
            Next::Abort => return Ok(Finished::Aborted),
        }
    }
    writer.finish().map_err(|e| e.to_string())?;
    Ok(Finished::Written)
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

    // Before: an existing file without an extension was taken for a folder, and the run
    // failed with exit 1 after the GPU had started.
    #[test]
    fn an_existing_file_without_an_image_extension_is_refused_up_front() {
        let file = std::env::temp_dir().join(format!("smush_out_{}", std::process::id()));
        std::fs::write(&file, b"notes").expect("write");
        let e = resolve(&file, true).expect_err("refused");
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("existing file"), "{e}");
        let _ = std::fs::remove_file(&file);
    }
}
