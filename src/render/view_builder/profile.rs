//! The per-pass profile (`render --profile`, the viewer's settings panel): what each pass of one
//! frame costs. With GPU timestamp queries when the device has them (a timestamp before the
//! first pass and after each, in one command buffer: the passes' own GPU time, no submit
//! latency), else each pass is submitted alone and waited for (CPU wall time per pass on the
//! queue: on lavapipe, which runs on the CPU, close to its GPU time; on a real GPU it includes a
//! submit's latency). The result says which was used.
use super::Renderer;
use crate::error::{Error, Result};
use crate::render::passes::{FrameCtx, FramePass, FRAME};
use crate::render::{GpuScene, RenderError};
use crate::scene::{Camera, RenderSettings};

/// The device features GPU timing needs (asked for in `gpu::context::REQUESTED_FEATURES`).
pub const TIMESTAMP_FEATURES: wgpu::Features =
    wgpu::Features::TIMESTAMP_QUERY.union(wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS);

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

/// One frame's cost per pass, in frame order; passes that did not run are left out.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameProfile {
    pub timing: Timing,
    pub width: u32,
    pub height: u32,
    /// (pass name, milliseconds).
    pub passes: Vec<(&'static str, f64)>,
}

impl FrameProfile {
    pub fn total_ms(&self) -> f64 {
        self.passes.iter().map(|(_, ms)| ms).sum()
    }
}

impl Renderer {
    /// Whether this device can time passes on the GPU ([`Timing::Gpu`]).
    pub fn has_gpu_timing(&self) -> bool {
        self.ctx.device.features().contains(TIMESTAMP_FEATURES)
    }

    /// Costly: renders one frame of the renderer's view (the shadow map included) and measures
    /// each pass: GPU timestamps where the device has them, else CPU timing.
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
    /// device without timestamp queries measures with the CPU (the result says so).
    pub fn profile_frame_with(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
        timing: Timing,
    ) -> Result<FrameProfile> {
        let (w, h) = self.check_size(settings)?;
        self.ensure_targets(w, h, Self::frame_samples(scene, settings));
        let Some(mut view) = self.sized.take() else {
            return Err(RenderError::NothingRendered.into());
        };
        // The shadow map is part of what is measured: draw it again.
        self.shadow_key = None;
        let timing = match timing {
            Timing::Gpu if !self.has_gpu_timing() => Timing::Cpu,
            t => t,
        };
        let device = self.ctx.device.clone();
        let queue = self.ctx.queue.clone();
        let result =
            self.frame_ctx(&mut view, scene, camera, settings)
                .and_then(|ctx| match timing {
                    Timing::Gpu => gpu_times(&ctx, &device, &queue),
                    Timing::Cpu => Ok(cpu_times(&ctx, &device, &queue)),
                });
        self.sized = Some(view);
        Ok(FrameProfile {
            timing,
            width: w,
            height: h,
            passes: result?,
        })
    }
}

fn ran(ctx: &FrameCtx) -> Vec<FramePass> {
    FRAME.into_iter().filter(|p| ctx.runs(*p)).collect()
}

/// Each pass submitted alone; the wall time until the queue is idle again.
fn cpu_times(
    ctx: &FrameCtx,
    device: &wgpu::Device,
    queue: &wgpu::Queue,
) -> Vec<(&'static str, f64)> {
    ran(ctx)
        .into_iter()
        .map(|pass| {
            let mut encoder = device.create_command_encoder(&Default::default());
            ctx.encode(pass, &mut encoder);
            let start = std::time::Instant::now();
            queue.submit([encoder.finish()]);
            let _ = device.poll(wgpu::PollType::wait_indefinitely());
            (pass.name(), start.elapsed().as_secs_f64() * 1000.0)
        })
        .collect()
}

/// One command buffer: a timestamp before the first pass and after each, resolved and read back.
fn gpu_times(
    ctx: &FrameCtx,
    device: &wgpu::Device,
    queue: &wgpu::Queue,
) -> Result<Vec<(&'static str, f64)>> {
    let passes = ran(ctx);
    let count = passes.len() as u32 + 1;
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
    encoder.write_timestamp(&queries, 0);
    for (i, pass) in passes.iter().enumerate() {
        ctx.encode(*pass, &mut encoder);
        encoder.write_timestamp(&queries, i as u32 + 1);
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
    Ok(passes
        .iter()
        .zip(ticks.windows(2))
        .map(|(pass, t)| {
            (
                pass.name(),
                t[1].saturating_sub(t[0]) as f64 * ns_per_tick / 1e6,
            )
        })
        .collect())
}
