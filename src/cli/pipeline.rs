//! Batch pipelining for `render` over many inputs (issue 23): the next input is read and
//! converted on a loader thread while the GPU draws the current one, and finished images are
//! encoded and written on a writer thread, so the GPU (on lavapipe: both cores) does not wait
//! for file reading, BC deswizzling or PNG encoding. At most one scene is read ahead and two
//! finished jobs wait to be written; results come back in input order, so the manifest, the
//! error lines and the exit code are what a sequential run gives.
use super::anim_opt::{self, Sequence};
use super::batch::{Manifest, Record};
use super::error::CliError;
use super::logging::error_line;
use crate::load::error::catch_panic;
use crate::scene::Scene;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, SyncSender};
use std::thread::Scope;

/// How finished images are written (the same for every job of a run).
#[derive(Debug, Clone, Copy)]
pub struct WriteSpec {
    pub sequence: Sequence,
    /// An animation was read: `--frames` writes numbered files.
    pub animated: bool,
    pub fps: f32,
}

/// One job's images and where they go.
pub struct WriteJob {
    pub images: Vec<image::RgbaImage>,
    pub out: PathBuf,
}

/// Reads every input of `inputs` in order on a thread of `scope`, one ahead of the receiver;
/// a panic while reading is that input's error. Dropping the receiver stops it.
pub fn loader<'scope, 'env, F>(
    scope: &'scope Scope<'scope, 'env>,
    inputs: Vec<Option<PathBuf>>,
    load: F,
) -> Receiver<crate::Result<Scene>>
where
    F: Fn(Option<&Path>) -> crate::Result<Scene> + Send + 'scope,
{
    let (send, receive) = mpsc::sync_channel(1);
    scope.spawn(move || {
        for input in inputs {
            let subject = input.clone().unwrap_or_else(|| PathBuf::from("demo"));
            let scene = catch_panic(&subject, "reading", || load(input.as_deref()));
            if send.send(scene).is_err() {
                return;
            }
        }
    });
    receive
}

/// Writes each [`WriteJob`] sent to it on a thread of `scope`, in order, and sends back each
/// one's result. Dropping the sender ends the thread after the jobs already sent.
pub fn writer<'scope, 'env>(
    scope: &'scope Scope<'scope, 'env>,
    spec: WriteSpec,
) -> (SyncSender<WriteJob>, Receiver<crate::Result<()>>) {
    let (send_job, jobs) = mpsc::sync_channel::<WriteJob>(2);
    let (send_result, results) = mpsc::channel();
    scope.spawn(move || {
        for job in jobs {
            let result = catch_panic(&job.out, "writing", || write(&job, spec));
            if send_result.send(result).is_err() {
                return;
            }
        }
    });
    (send_job, results)
}

/// One job's files: a GIF or APNG of every frame, numbered PNGs, or one PNG.
pub fn write(job: &WriteJob, spec: WriteSpec) -> crate::Result<()> {
    let images = &job.images;
    match spec.sequence {
        Sequence::Gif | Sequence::Apng => super::output::write_animation(
            images,
            &job.out,
            spec.fps,
            spec.sequence == Sequence::Gif,
        ),
        Sequence::Images { numbered } if numbered && spec.animated => {
            images.iter().enumerate().try_for_each(|(i, img)| {
                super::output::write_image(img, &anim_opt::numbered(&job.out, i))
            })
        }
        // One image (also a --frames run whose animation could not be read: the bind pose,
        // to the first frame's file).
        Sequence::Images { numbered } => {
            let out = if numbered {
                anim_opt::numbered(&job.out, 0)
            } else {
                job.out.clone()
            };
            images
                .first()
                .map_or(Ok(()), |img| super::output::write_image(img, &out))
        }
    }
}

/// A job rendered (or failed) whose record waits for the jobs before it, or for its files.
pub struct Pending<'a> {
    pub name: &'a Path,
    pub out: &'a Path,
    /// Reading wait and rendering (writing overlaps the next input).
    pub ms: u64,
    /// The job's error; `None` while the writer has its images.
    pub error: Option<String>,
}

/// The records of a run, made in input order as the writer's results come back.
#[derive(Default)]
pub struct Outcomes<'a> {
    pub pending: std::collections::VecDeque<Pending<'a>>,
    pub written: usize,
    pub errors: usize,
}

impl Outcomes<'_> {
    /// Records every pending job whose outcome is known, in order: its error line, its
    /// manifest line. `wait`: wait for the writer's remaining results (the end of the run).
    pub fn report(
        &mut self,
        results: &std::sync::mpsc::Receiver<crate::Result<()>>,
        manifest: &mut Manifest,
        wait: bool,
    ) -> Result<(), CliError> {
        use std::sync::mpsc::TryRecvError;
        while let Some(front) = self.pending.front() {
            let error = match &front.error {
                Some(e) => Some(e.clone()),
                None => {
                    let result = if wait {
                        results.recv().ok()
                    } else {
                        match results.try_recv() {
                            Ok(r) => Some(r),
                            Err(TryRecvError::Empty) => break,
                            Err(TryRecvError::Disconnected) => None,
                        }
                    };
                    match result {
                        Some(Ok(())) => None,
                        Some(Err(e)) => Some(e.to_string()),
                        None => Some("the writing thread stopped".to_string()),
                    }
                }
            };
            let Some(job) = self.pending.pop_front() else {
                break;
            };
            if let Some(e) = &error {
                error_line(e);
                self.errors += 1;
            } else {
                self.written += 1;
            }
            manifest.write(&Record {
                input: job.name,
                output: error.is_none().then_some(job.out),
                status: if error.is_none() { "ok" } else { "error" },
                error,
                ms: job.ms,
            })?;
        }
        Ok(())
    }
}
