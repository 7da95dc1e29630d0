//! The per-pass profile (`render --profile`, the viewer's settings panel): what each pass of a
//! *steady* frame costs. [`WARM_UP`] frames first (pipelines built, llvmpipe's JIT paid, the
//! shadow map drawn), then [`MEASURED`] steady frames, each pass's time the median over them.
//! With GPU timestamp queries when the device has them (a timestamp before the first pass and
//! after each, in one command buffer: the passes' own GPU time, no submit latency), else each
//! pass is submitted alone and waited for (CPU wall time per pass on the queue: on lavapipe,
//! which runs on the CPU, close to its GPU time; on a real GPU it includes a submit's latency).
//! The result says which was used. Beside the frame: the shadow map's redraw, timed apart (a
//! steady frame of a still model does not redraw it), and the pass floor ([`PassFloor`]) at the
//! same size, timed the same way, so every pass also reads in floors.
use super::{Renderer, View};
use crate::error::{Error, Result};
use crate::render::floor::PassFloor;
use crate::render::passes::{FrameCtx, FramePass, FRAME};
use crate::render::recorder::{FrameStats, Recorder};
use crate::render::{GpuScene, RenderError};
use crate::scene::{Camera, RenderSettings};
use crate::shader_interface::layouts::FLOOR;

/// Frames drawn before measuring: the first builds pipelines and pays llvmpipe's JIT, the
/// second is the first steady one.
pub const WARM_UP: u32 = 2;
/// Steady frames measured; each pass's time is their median.
pub const MEASURED: u32 = 5;

/// The device features GPU timing needs (asked for in `gpu::context::REQUESTED_FEATURES`).
pub use crate::gpu::context::TIMESTAMP_FEATURES;

/// How a profile's times were measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Timing {
    /// GPU timestamp queries around each pass.
    Gpu,
    /// Wall time of each pass submitted alone and waited for.
    Cpu,
}

impl Timing {
    /// One line for the output: which timing, and why CPU when it is.
    pub fn describe(self) -> &'static str {
        match self {
            Timing::Gpu => "GPU time per pass from timestamp queries",
            Timing::Cpu => "CPU wall time per pass, each submitted alone and waited for",
        }
    }
}

/// A steady frame's cost per pass, in frame order; passes that did not run are left out.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameProfile {
    pub timing: Timing,
    pub width: u32,
    pub height: u32,
    /// Steady frames measured (after [`WARM_UP`]); each time is the median over them.
    pub frames: u32,
    /// (pass name, milliseconds).
    pub passes: Vec<(&'static str, f64)>,
    /// The shadow map's redraw (median over the same count), not part of a steady frame;
    /// `None` when the frame draws no shadow.
    pub shadow_redraw_ms: Option<f64>,
    /// A trivial fullscreen pass into an HDR target of the frame's size, timed the same way.
    pub floor_ms: f64,
    /// What a steady frame recorded (passes, draws, pixels, creations).
    pub stats: FrameStats,
}

impl FrameProfile {
    pub fn total_ms(&self) -> f64 {
        self.passes.iter().map(|(_, ms)| ms).sum()
    }

    /// `ms` in pass floors (0 when the floor measured nothing).
    pub fn floors(&self, ms: f64) -> f64 {
        if self.floor_ms > 0.0 {
            ms / self.floor_ms
        } else {
            0.0
        }
    }
}

/// The median of `values` (0 for none).
pub fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

impl Renderer {
    /// Whether this device can time passes on the GPU ([`Timing::Gpu`]).
    pub fn has_gpu_timing(&self) -> bool {
        self.ctx.device.features().contains(TIMESTAMP_FEATURES)
    }

    /// Costly: [`WARM_UP`] + [`MEASURED`] frames of the renderer's view, a shadow redraw and
    /// the pass floor, measured pass by pass: GPU timestamps where the device has them, else
    /// CPU timing.
    pub fn profile_frame(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
    ) -> Result<FrameProfile> {
        let timing = if self.has_gpu_timing() {
            Timing::Gpu
        } else {
            Timing::Cpu
        };
        self.profile_frame_with(scene, camera, settings, timing)
    }

    /// Costly: as [`Renderer::profile_frame`] with the timing asked for; `Timing::Gpu` on a
    /// device without timestamp queries measures with the CPU (the result says so). The view
    /// ends holding the frame, as after [`Renderer::render_frame`].
    pub fn profile_frame_with(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
        timing: Timing,
    ) -> Result<FrameProfile> {
        let timing = match timing {
            Timing::Gpu if !self.has_gpu_timing() => Timing::Cpu,
            t => t,
        };
        let (w, h) = self.check_size(settings)?;
        // The shadow map is drawn in the warm-up and once more apart, as a redraw.
        self.shadow_key = None;
        for _ in 0..WARM_UP {
            self.render_frame(scene, camera, settings)?;
            self.ctx.wait_idle();
        }
        let Some(mut view) = self.sized.take() else {
            return Err(RenderError::NothingRendered.into());
        };
        let result = self.measure(&mut view, scene, camera, settings, timing);
        self.sized = Some(view);
        let (passes, shadow_redraw_ms) = result?;
        let floor = self.pass_floor(w, h);
        let mut floors = Vec::new();
        for _ in 0..=MEASURED {
            floors.push(time_each(self, timing, 1, |_, r| floor.encode(r))?[0]);
        }
        // The first floor pays its JIT.
        let floor_ms = median(&mut floors[1..]);
        let stats = self.last_frame_stats().cloned().unwrap_or_default();
        Ok(FrameProfile {
            timing,
            width: w,
            height: h,
            frames: MEASURED,
            passes,
            shadow_redraw_ms,
            floor_ms,
            stats,
        })
    }

    /// The steady frames' per-pass medians, then the shadow redraw's (when it runs).
    #[allow(clippy::type_complexity)]
    fn measure(
        &mut self,
        view: &mut View,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
        timing: Timing,
    ) -> Result<(Vec<(&'static str, f64)>, Option<f64>)> {
        let mut names: Vec<FramePass> = Vec::new();
        let mut times: Vec<Vec<f64>> = Vec::new();
        for _ in 0..MEASURED {
            let ctx = self.frame_ctx(view, scene, camera, settings)?;
            let ran = ran(&ctx);
            let t = time_each(ctx.renderer, timing, ran.len(), |i, r| {
                ctx.encode(ran[i], r)
            })?;
            if names.is_empty() {
                names = ran.clone();
                times = vec![Vec::new(); ran.len()];
            }
            // A frame that ran other passes than the first (a pose changed meanwhile) is left
            // out rather than mixed in.
            if ran == names {
                for (list, ms) in times.iter_mut().zip(t) {
                    list.push(ms);
                }
            }
        }
        let passes = names
            .iter()
            .zip(times.iter_mut())
            .map(|(p, t)| (p.name(), median(t)))
            .collect();
        // The redraw alone: forget the map, so the next frame's context draws it again.
        let mut redraws = Vec::new();
        for _ in 0..MEASURED {
            self.shadow_key = None;
            let ctx = self.frame_ctx(view, scene, camera, settings)?;
            if !ctx.runs(FramePass::Shadow) {
                break;
            }
            redraws.push(
                time_each(ctx.renderer, timing, 1, |_, r| {
                    ctx.encode(FramePass::Shadow, r)
                })?[0],
            );
        }
        let shadow = (!redraws.is_empty()).then(|| median(&mut redraws));
        Ok((passes, shadow))
    }

    /// Costly: a [`PassFloor`] of `width`×`height` from the current shader modules.
    pub fn pass_floor(&self, width: u32, height: u32) -> PassFloor {
        let device = &self.ctx.device;
        PassFloor::new(device, &self.modules.module(device, &FLOOR), width, height)
    }
}

fn ran(ctx: &FrameCtx) -> Vec<FramePass> {
    FRAME.into_iter().filter(|p| ctx.runs(*p)).collect()
}

/// Times `count` segments, each recorded by `record(i, recorder)`: with timestamps around each
/// in one command buffer ([`Timing::Gpu`]), or each submitted alone and waited for.
fn time_each(
    r: &Renderer,
    timing: Timing,
    count: usize,
    record: impl Fn(usize, &mut Recorder),
) -> Result<Vec<f64>> {
    let device = &r.ctx.device;
    let queue = &r.ctx.queue;
    match timing {
        Timing::Cpu => Ok((0..count)
            .map(|i| {
                let mut encoder = device.create_command_encoder(&Default::default());
                record(i, &mut Recorder::new(&mut encoder));
                let start = std::time::Instant::now();
                queue.submit([encoder.finish()]);
                let _ = device.poll(wgpu::PollType::wait_indefinitely());
                start.elapsed().as_secs_f64() * 1000.0
            })
            .collect()),
        Timing::Gpu => gpu_times(device, queue, count, record),
    }
}

/// One command buffer: a timestamp before the first segment and after each, resolved and read
/// back.
fn gpu_times(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    segments: usize,
    record: impl Fn(usize, &mut Recorder),
) -> Result<Vec<f64>> {
    let count = segments as u32 + 1;
    let queries = device.create_query_set(&wgpu::QuerySetDescriptor {
        label: Some("profile"),
        ty: wgpu::QueryType::Timestamp,
        count,
    });
    let size = u64::from(count) * 8;
    let buffer = |label, usage| {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage,
            mapped_at_creation: false,
        })
    };
    use wgpu::BufferUsages as U;
    let resolved = buffer("profile resolve", U::QUERY_RESOLVE | U::COPY_SRC);
    let read = buffer("profile read", U::COPY_DST | U::MAP_READ);
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut recorder = Recorder::new(&mut encoder);
        recorder.encoder().write_timestamp(&queries, 0);
        for i in 0..segments {
            record(i, &mut recorder);
            recorder.encoder().write_timestamp(&queries, i as u32 + 1);
        }
    }
    encoder.resolve_query_set(&queries, 0..count, &resolved, 0);
    encoder.copy_buffer_to_buffer(&resolved, 0, &read, 0, size);
    queue.submit([encoder.finish()]);
    let bytes = crate::render::readback::map_buffer(device, &read)?;
    let ticks: Vec<u64> = bytes
        .chunks_exact(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap_or_default()))
        .collect();
    if ticks.len() != count as usize {
        return Err(Error::from(RenderError::Readback {
            what: "timestamp",
            got: bytes.len(),
            want: size as usize,
        }));
    }
    let ns_per_tick = f64::from(queue.get_timestamp_period());
    Ok(ticks
        .windows(2)
        .map(|t| t[1].saturating_sub(t[0]) as f64 * ns_per_tick / 1e6)
        .collect())
}
