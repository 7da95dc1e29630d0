//! The frame's command encoder with counters, and what they count ([`FrameStats`]). Every pass
//! a frame records goes through a [`Recorder`], so the counts are what the frame really
//! recorded, not what a pass says of itself: render and compute passes begun, draw calls,
//! vertices submitted, dispatches, and pixels written (each colour attachment's area × its
//! samples; a depth-only pass counts its depth target). Counting needs no clock, so the cost
//! guard (tests/integration/cost_guard.rs) checks a frame's work against budgets on any machine.
//! Cheap: a few integer additions per pass and draw.
use super::passes::FramePass;
use std::ops::{Deref, DerefMut, Range};

/// What one slot of a frame (or any recording) did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PassStats {
    /// Render and compute passes begun.
    pub passes: u32,
    pub draws: u32,
    /// Draws of the fullscreen triangle (bloom steps, post, shadow moments).
    pub fullscreen_draws: u32,
    /// Vertices (or indices) the draws submitted, times their instances.
    pub vertices: u64,
    pub dispatches: u32,
    /// Σ over render passes of each colour attachment's width × height × samples (the depth
    /// target's for a pass without colour).
    pub pixels: u64,
}

impl PassStats {
    pub fn add(&mut self, o: &PassStats) {
        self.passes += o.passes;
        self.draws += o.draws;
        self.fullscreen_draws += o.fullscreen_draws;
        self.vertices += o.vertices;
        self.dispatches += o.dispatches;
        self.pixels += o.pixels;
    }
}

/// GPU objects created while a frame was prepared and recorded (on the recording thread, plus
/// the pipelines the renderer built for it): a steady frame creates none.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Created {
    pub pipelines: u64,
    pub bind_groups: u64,
    pub buffers: u64,
}

/// What one frame of one view recorded, per slot of [`super::passes::FRAME`] that ran.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrameStats {
    pub width: u32,
    pub height: u32,
    pub passes: Vec<(FramePass, PassStats)>,
    pub created: Created,
}

impl FrameStats {
    /// The counts of one slot (zero when it did not run).
    pub fn of(&self, pass: FramePass) -> PassStats {
        self.passes
            .iter()
            .find(|(p, _)| *p == pass)
            .map(|(_, s)| *s)
            .unwrap_or_default()
    }

    pub fn ran(&self, pass: FramePass) -> bool {
        self.passes.iter().any(|(p, _)| *p == pass)
    }

    pub fn total(&self) -> PassStats {
        let mut t = PassStats::default();
        for (_, s) in &self.passes {
            t.add(s);
        }
        t
    }

    /// Pixels written, in fullscreen passes of this view's size (a 4× MSAA model pass is 4).
    pub fn fullscreen_equivalents(&self, stats: &PassStats) -> f64 {
        stats.pixels as f64 / (u64::from(self.width) * u64::from(self.height)).max(1) as f64
    }

    /// One line per slot and a total, for `render --profile` and the viewer.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let line = |name: &str, s: &PassStats| {
            format!(
                "  {name:<16} {:>3} passes {:>5} draws {:>9} vertices {:>6.2} fullscreen-eq\n",
                s.passes,
                s.draws,
                s.vertices,
                self.fullscreen_equivalents(s)
            )
        };
        for (pass, s) in &self.passes {
            out.push_str(&line(pass.name(), s));
        }
        out.push_str(&line("total", &self.total()));
        out
    }
}

/// A command encoder that counts what is recorded into it; see the module docs.
pub struct Recorder<'e> {
    encoder: &'e mut wgpu::CommandEncoder,
    stats: PassStats,
}

impl<'e> Recorder<'e> {
    pub fn new(encoder: &'e mut wgpu::CommandEncoder) -> Self {
        Recorder {
            encoder,
            stats: PassStats::default(),
        }
    }

    /// The encoder itself, for what is not a pass (copies, timestamps, queries).
    pub fn encoder(&mut self) -> &mut wgpu::CommandEncoder {
        self.encoder
    }

    /// The counts since the last call (or since [`Recorder::new`]), reset to zero.
    pub fn take_stats(&mut self) -> PassStats {
        std::mem::take(&mut self.stats)
    }

    /// Begins a render pass and counts its pixels.
    pub fn render_pass<'p>(
        &'p mut self,
        desc: &wgpu::RenderPassDescriptor<'_>,
    ) -> CountedRenderPass<'p> {
        let area = |v: &wgpu::TextureView| {
            let t = v.texture();
            u64::from(t.width()) * u64::from(t.height()) * u64::from(t.sample_count())
        };
        let colour: u64 = desc
            .color_attachments
            .iter()
            .flatten()
            .map(|a| area(a.view))
            .sum();
        let pixels = if desc.color_attachments.iter().flatten().next().is_some() {
            colour
        } else {
            desc.depth_stencil_attachment
                .as_ref()
                .map(|d| area(d.view))
                .unwrap_or(0)
        };
        self.stats.passes += 1;
        self.stats.pixels += pixels;
        CountedRenderPass {
            pass: self.encoder.begin_render_pass(desc),
            stats: &mut self.stats,
        }
    }

    /// Begins a compute pass.
    pub fn compute_pass<'p>(&'p mut self, label: &str) -> CountedComputePass<'p> {
        self.stats.passes += 1;
        CountedComputePass {
            pass: self
                .encoder
                .begin_compute_pass(&wgpu::ComputePassDescriptor {
                    label: Some(label),
                    timestamp_writes: None,
                }),
            stats: &mut self.stats,
        }
    }
}

fn span(r: &Range<u32>) -> u64 {
    u64::from(r.end.saturating_sub(r.start))
}

/// A render pass whose draws are counted; everything else is the pass itself (deref).
pub struct CountedRenderPass<'p> {
    pass: wgpu::RenderPass<'p>,
    stats: &'p mut PassStats,
}

impl CountedRenderPass<'_> {
    pub fn draw(&mut self, vertices: Range<u32>, instances: Range<u32>) {
        self.stats.draws += 1;
        self.stats.vertices += span(&vertices) * span(&instances);
        self.pass.draw(vertices, instances);
    }

    pub fn draw_indexed(&mut self, indices: Range<u32>, base_vertex: i32, instances: Range<u32>) {
        self.stats.draws += 1;
        self.stats.vertices += span(&indices) * span(&instances);
        self.pass.draw_indexed(indices, base_vertex, instances);
    }

    /// The fullscreen triangle (shaders/common.wgsl `fullscreen_triangle`).
    pub fn draw_fullscreen(&mut self) {
        self.stats.fullscreen_draws += 1;
        self.draw(0..3, 0..1);
    }
}

impl<'p> Deref for CountedRenderPass<'p> {
    type Target = wgpu::RenderPass<'p>;
    fn deref(&self) -> &Self::Target {
        &self.pass
    }
}

impl DerefMut for CountedRenderPass<'_> {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.pass
    }
}

/// A compute pass whose dispatches are counted.
pub struct CountedComputePass<'p> {
    pass: wgpu::ComputePass<'p>,
    stats: &'p mut PassStats,
}

impl CountedComputePass<'_> {
    pub fn dispatch_workgroups(&mut self, x: u32, y: u32, z: u32) {
        self.stats.dispatches += 1;
        self.pass.dispatch_workgroups(x, y, z);
    }
}

impl<'p> Deref for CountedComputePass<'p> {
    type Target = wgpu::ComputePass<'p>;
    fn deref(&self) -> &Self::Target {
        &self.pass
    }
}

impl DerefMut for CountedComputePass<'_> {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.pass
    }
}
