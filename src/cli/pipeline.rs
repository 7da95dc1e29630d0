//! Batch pipelining for `render` over many inputs (issue 23): the next input is read and
//! converted on a loader thread while the GPU draws the current one, and finished images are
//! encoded and written on a writer thread, so the GPU (on lavapipe: both cores) does not wait
//! for file reading, BC deswizzling or PNG encoding. At most one scene is read ahead and two
//! finished jobs wait to be written; results come back in input order, so the manifest, the
//! error lines and the exit code are what a sequential run gives.
use super::anim_opt::Sequence;
use super::batch::{Manifest, Record};
use super::error::CliError;
use super::logging::error_line;
use super::output::{write_sequence, Next, SequenceFiles};
use crate::load::error::catch_panic;
use crate::scene::Scene;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, SyncSender};
use std::thread::Scope;

/// How finished images are written (the same for every job of a run).
#[derive(Debug, Clone, Copy)]
pub struct WriteSpec {
    pub sequence: Sequence,
    pub fps: f32,
}

/// What the render loop sends the writer: per job `Start`, its frames as they are read back,
/// then `End` (the writer sends back the job's result) or `Abort` (the job failed while
/// rendering; no result comes back for it). The channel holds two messages, so at most a few
/// frames are in memory whatever the frame count.
pub enum WriteMsg {
    Start {
        out: PathBuf,
        /// How many frames follow (an APNG declares it up front).
        frames: usize,
    },
    Frame(image::RgbaImage),
    End,
    Abort,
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

/// Writes each job sent to it ([`WriteMsg`]) on a thread of `scope`, in order, frame by frame
/// as the frames come, and sends back each finished job's result. Dropping the sender ends
/// the thread after the messages already sent.
pub fn writer<'scope, 'env>(
    scope: &'scope Scope<'scope, 'env>,
    spec: WriteSpec,
) -> (SyncSender<WriteMsg>, Receiver<crate::Result<()>>) {
    let (send_msg, messages) = mpsc::sync_channel::<WriteMsg>(2);
    let (send_result, results) = mpsc::channel();
    scope.spawn(move || {
        let mut messages = messages.into_iter();
        while let Some(msg) = messages.next() {
            let WriteMsg::Start { out, frames } = msg else {
                // Frames of a job whose start was lost: nothing to write them to.
                continue;
            };
            let mut job = JobFrames {
                messages: &mut messages,
                ended: None,
            };
            let result = catch_panic(&out, "writing", || {
                write_sequence(files(spec), &out, frames, spec.fps, &mut || job.next())
            });
            // An error left frames unread: skip to the job's end so the next job starts clean.
            while job.ended.is_none() {
                job.next();
            }
            let ended = job.ended;
            let result = match (result, ended) {
                (_, Some(false)) => continue,
                (Ok(_), _) => Ok(()),
                (Err(e), _) => Err(e),
            };
            if send_result.send(result).is_err() {
                return;
            }
        }
    });
    (send_msg, results)
}

/// How a job is written under `spec`.
fn files(spec: WriteSpec) -> SequenceFiles {
    match spec.sequence {
        Sequence::Gif => SequenceFiles::Gif,
        Sequence::Apng => SequenceFiles::Apng,
        // Numbered also when the animation could not be read (one bind-pose frame, to the
        // first frame's file).
        Sequence::Images { numbered: true } => SequenceFiles::Numbered,
        Sequence::Images { numbered: false } => SequenceFiles::One,
    }
}

/// One job's messages, up to its End or Abort (`ended`: which came, `true` for End).
struct JobFrames<'a> {
    messages: &'a mut std::sync::mpsc::IntoIter<WriteMsg>,
    ended: Option<bool>,
}

impl JobFrames<'_> {
    fn next(&mut self) -> Next {
        if let Some(end) = self.ended {
            return if end { Next::End } else { Next::Abort };
        }
        match self.messages.next() {
            Some(WriteMsg::Frame(img)) => Next::Frame(img),
            Some(WriteMsg::End) => {
                self.ended = Some(true);
                Next::End
            }
            // A new job's start cannot come before this one's end; treat it (and a closed
            // channel) as an abort.
            Some(WriteMsg::Abort | WriteMsg::Start { .. }) | None => {
                self.ended = Some(false);
                Next::Abort
            }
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
