//! `render --anim FILE.nuanmb` and its frame options: which frames of the animation to render,
//! and how they are written (one PNG per frame, or one animated GIF/APNG).
//!
//! - `--frame N` (fractional allowed; default 0): one image, at `-o`.
//! - `--frames A..B[:STEP]`: frames A, A+STEP, … up to B included; `-o out.png` becomes
//!   `out_0000.png`, `out_0001.png`, … (numbered in order, whatever the frame numbers), a batch
//!   directory gets `NAME_0000.png`, ….
//! - `--gif OUT` / `--apng OUT`: one animated image of those frames (the whole animation
//!   without `--frames`) at `--fps` (default 60, the game's rate); OUT is a file for one model,
//!   a directory for a batch (`NAME.gif` / `NAME.png`).
//!
//! `--frame N` outside the animation is clamped to it with a warning; `--frames` writes only
//! the frames the animation has (one warning with the range, an error when there are none);
//! the whole animation is refused beyond [`MAX_WHOLE_FRAMES`] (pass `--frames`). A nuanmb that cannot be
//! read is reported with its path; each model then renders once in its bind pose (to the
//! first frame's file) and the exit code is 1.
use crate::anim::MAX_WHOLE_FRAMES;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug, Clone)]
pub struct AnimArgs {
    /// Pose the model with this animation (.nuanmb): bones, visibility and material tracks.
    #[arg(long, value_name = "FILE.nuanmb")]
    pub anim: Option<PathBuf>,
    /// The frame of `--anim` to render (fractional frames interpolate; default 0).
    #[arg(long, requires = "anim", conflicts_with = "frames", value_parser = parse_frame, allow_hyphen_values = true)]
    pub frame: Option<f32>,
    /// Frames A..B[:STEP] of `--anim` (B included, STEP default 1): one PNG each
    /// (`-o out.png` → out_0000.png, out_0001.png, …), or the frames of `--gif`/`--apng`.
    #[arg(long, value_name = "A..B[:STEP]", requires = "anim", value_parser = parse_frames)]
    pub frames: Option<FrameRange>,
    /// Write one animated GIF of the frames here (a file for one model, a directory for
    /// several). Replaces `-o`.
    #[arg(long, value_name = "OUT.gif", requires = "anim", conflicts_with_all = ["apng", "output"])]
    pub gif: Option<PathBuf>,
    /// Write one animated PNG (APNG) of the frames here (a file for one model, a directory for
    /// several). Replaces `-o`.
    #[arg(
        long,
        value_name = "OUT.png",
        requires = "anim",
        conflicts_with = "output"
    )]
    pub apng: Option<PathBuf>,
    /// Frames per second of `--gif`/`--apng` (the game runs at 60).
    #[arg(long, default_value_t = DEFAULT_FPS, value_parser = parse_fps)]
    pub fps: f32,
}

/// The game's frame rate.
pub const DEFAULT_FPS: f32 = 60.0;

impl Default for AnimArgs {
    /// What clap gives without animation options.
    fn default() -> Self {
        AnimArgs {
            anim: None,
            frame: None,
            frames: None,
            gif: None,
            apng: None,
            fps: DEFAULT_FPS,
        }
    }
}

/// `--frames A..B[:STEP]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameRange {
    pub start: f32,
    pub end: f32,
    pub step: f32,
}

/// The most frames one `--frames` may ask for (a typo like `0..1e9` is refused, not run).
pub const MAX_FRAMES: usize = 100_000;

impl FrameRange {
    /// The frames, start to end included (within a step's thousandth, so 0..1:0.1 ends at 1).
    pub fn frames(&self) -> Vec<f32> {
        let count = ((self.end - self.start) / self.step + 1e-3).floor() as usize + 1;
        (0..count)
            .map(|i| self.start + self.step * i as f32)
            .collect()
    }
}

fn parse_frame(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(f) if f.is_finite() => Ok(f),
        _ => Err(format!("'{s}': expected a frame number (e.g. 12 or 12.5)")),
    }
}

fn parse_frames(s: &str) -> Result<FrameRange, String> {
    let bad = || format!("'{s}': expected A..B or A..B:STEP (e.g. 0..59 or 0..10:0.5)");
    let (range, step) = match s.split_once(':') {
        Some((r, st)) => (r, Some(st)),
        None => (s, None),
    };
    let (a, b) = range.split_once("..").ok_or_else(bad)?;
    let num = |t: &str| t.trim().parse::<f32>().ok().filter(|v| v.is_finite());
    let (start, end) = (num(a).ok_or_else(bad)?, num(b).ok_or_else(bad)?);
    let step = match step {
        Some(st) => num(st).ok_or_else(bad)?,
        None => 1.0,
    };
    if step <= 0.0 {
        return Err(format!("'{s}': the step must be above 0"));
    }
    if end < start {
        return Err(format!(
            "'{s}': the last frame {end} is before the first {start}"
        ));
    }
    let r = FrameRange { start, end, step };
    if (end - start) / step >= MAX_FRAMES as f32 {
        return Err(format!(
            "'{s}': more than {MAX_FRAMES} frames; use a larger step"
        ));
    }
    Ok(r)
}

fn parse_fps(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(f) if f.is_finite() && f > 0.0 && f <= 1000.0 => Ok(f),
        _ => Err(format!(
            "'{s}': expected frames per second above 0, at most 1000"
        )),
    }
}

/// How the frames of one model are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sequence {
    /// One PNG (or JPEG) per frame; numbered when there are several.
    Images {
        numbered: bool,
    },
    Gif,
    Apng,
}

impl AnimArgs {
    /// The output for animated images (`--gif`/`--apng`), which replaces `-o`.
    pub fn animated_output(&self) -> Option<&Path> {
        self.gif.as_deref().or(self.apng.as_deref())
    }

    pub fn sequence(&self) -> Sequence {
        if self.gif.is_some() {
            Sequence::Gif
        } else if self.apng.is_some() {
            Sequence::Apng
        } else {
            Sequence::Images {
                numbered: self.frames.is_some(),
            }
        }
    }

    /// The frames to render of `anim` (its file and last frame; `None`: no readable
    /// animation, one bind-pose image). `--frames` keeps the frames the animation has and
    /// warns once about the rest; the whole animation (`--gif`/`--apng` alone) is refused
    /// beyond [`MAX_WHOLE_FRAMES`]. The error names the nuanmb.
    pub fn frames(&self, anim: Option<(&Path, f32)>) -> Result<FramePlan, String> {
        let Some((path, last)) = anim else {
            return Ok(FramePlan::one(0.0));
        };
        match (self.frames, self.frame) {
            (Some(r), _) => r.within(path, last),
            (None, Some(f)) => Ok(FramePlan::one(f)),
            (None, None) if self.animated_output().is_some() => {
                let count = last.max(0.0) as f64 + 1.0;
                if count > MAX_WHOLE_FRAMES as f64 {
                    return Err(format!(
                        "{}: the final frame index is {last} ({count} frames); the whole \
                         animation is rendered up to {MAX_WHOLE_FRAMES} frames: pass --frames \
                         A..B for the part you want",
                        path.display()
                    ));
                }
                Ok(FramePlan {
                    frames: FrameRange {
                        start: 0.0,
                        end: last.max(0.0),
                        step: 1.0,
                    }
                    .frames(),
                    warning: None,
                })
            }
            (None, None) => Ok(FramePlan::one(0.0)),
        }
    }
}

/// The frames one run renders, and a warning about frames `--frames` asked for that the
/// animation does not have (said once, not per frame).
#[derive(Debug, Clone, PartialEq)]
pub struct FramePlan {
    pub frames: Vec<f32>,
    pub warning: Option<String>,
}

impl FramePlan {
    fn one(frame: f32) -> Self {
        FramePlan {
            frames: vec![frame],
            warning: None,
        }
    }
}

impl FrameRange {
    /// The range's frames inside `[0, last]` (within a thousandth of a frame); an error when
    /// none is.
    fn within(&self, path: &Path, last: f32) -> Result<FramePlan, String> {
        let all = self.frames();
        let asked = all.len();
        let frames: Vec<f32> = all
            .into_iter()
            .filter(|f| (0.0..=last + 1e-3).contains(f))
            .collect();
        let range = format!("{}..{}:{}", self.start, self.end, self.step);
        if frames.is_empty() {
            return Err(format!(
                "{}: --frames {range} asks for none of the animation's frames (0..{last})",
                path.display()
            ));
        }
        let warning = (frames.len() < asked).then(|| {
            format!(
                "{}: the animation has frames 0..{last}; --frames {range} writes the {} that \
                 exist ({} to {}), {} past its end are left out",
                path.display(),
                frames.len(),
                frames[0],
                frames[frames.len() - 1],
                asked - frames.len()
            )
        });
        Ok(FramePlan { frames, warning })
    }
}

/// `out.png` → `out_0007.png` (index 7 of a `--frames` sequence).
pub fn numbered(path: &Path, index: usize) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let name = match path.extension() {
        Some(e) => format!("{stem}_{index:04}.{}", e.to_string_lossy()),
        None => format!("{stem}_{index:04}"),
    };
    path.with_file_name(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_ranges_include_their_end_and_refuse_nonsense() {
        let r = parse_frames("0..2").unwrap();
        assert_eq!(r.frames(), vec![0.0, 1.0, 2.0]);
        let r = parse_frames("0..1:0.25").unwrap();
        assert_eq!(r.frames(), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(parse_frames("3..3").unwrap().frames(), vec![3.0]);
        for bad in ["2..1", "0..5:0", "0..5:-1", "a..b", "5", "0..1e9", "0..inf"] {
            assert!(parse_frames(bad).is_err(), "{bad}");
        }
        assert!(parse_fps("0").is_err());
        assert!(parse_fps("30").is_ok());
    }

    #[test]
    fn numbered_names_keep_the_folder_and_extension() {
        assert_eq!(
            numbered(Path::new("out/walk.png"), 7),
            PathBuf::from("out/walk_0007.png")
        );
    }
}
