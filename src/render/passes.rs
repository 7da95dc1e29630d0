//! A frame as an ordered list of passes (guide, Render Order), each a small unit that encodes
//! into the frame's command encoder from the frame's resources ([`FrameCtx`]):
//! compute slot (skinning goes here) → shadow map → `_opaque` `_far` `_sort` → bloom → `_near`
//! → overlays (the floor grid) → colour grading. [`super::Renderer::encode_frame`] runs them
//! and hands back the command buffer; the caller submits. To add a pass: a variant here, its
//! `encode` arm, and its place in [`FRAME`].
use super::draw_lists::DrawLists;
use super::post::PostPass;
use super::recorder::{CountedRenderPass, Recorder};
use super::view::View;
use super::{GpuScene, Renderer};
use crate::gpu::pipelines::PipelineKey;
use crate::scene::RenderPass;

/// Work the compute slot runs before the model passes, e.g. skinning a scene's meshes into the
/// buffers the model and shadow passes read. Encoding is cheap (recording only).
pub trait ComputeJob: Send + Sync {
    fn label(&self) -> &str;
    /// Whether the next frame has work for it (skinning: a new pose); the compute slot is
    /// skipped when no job has any.
    fn pending(&self) -> bool {
        true
    }
    /// Records the job's compute passes (its own pipelines and bind groups) through the
    /// frame's [`Recorder`], which counts them.
    fn encode(&self, encoder: &mut Recorder);
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FramePass {
    /// The scene's [`ComputeJob`]s.
    Compute,
    /// The variance shadow map, when a program receives shadows and the scene or light changed.
    Shadow,
    /// `_opaque`, `_far`, `_sort` (clears the targets).
    Main,
    Bloom,
    /// `_near`, after bloom: it never blooms.
    Near,
    /// Drawn over the models with their depth, never bloomed: the floor grid, the skeleton.
    Overlays,
    /// Colour grading and the sRGB output.
    Post,
    /// Post-process anti-aliasing (FXAA) of the graded image into the output.
    Antialias,
}

/// The passes of a frame, in order.
pub const FRAME: [FramePass; 8] = [
    FramePass::Compute,
    FramePass::Shadow,
    FramePass::Main,
    FramePass::Bloom,
    FramePass::Near,
    FramePass::Overlays,
    FramePass::Post,
    FramePass::Antialias,
];

impl FramePass {
    pub fn name(self) -> &'static str {
        match self {
            FramePass::Compute => "compute",
            FramePass::Shadow => "shadow",
            FramePass::Main => "opaque+far+sort",
            FramePass::Bloom => "bloom",
            FramePass::Near => "near",
            FramePass::Overlays => "overlays",
            FramePass::Post => "post",
            FramePass::Antialias => "fxaa",
        }
    }
}

/// What one frame of one view draws with.
pub(super) struct FrameCtx<'a> {
    pub renderer: &'a Renderer,
    pub view: &'a View,
    pub scene: &'a GpuScene,
    pub lists: DrawLists,
    /// The debug-view entry point instead of the shaded one.
    pub debug: bool,
    pub bloom: bool,
    pub grid: bool,
    /// Draw the skeleton overlay (the scene has bone lines and the settings ask for them).
    pub bones: bool,
    /// Redraw the shadow map (the scene, its pose or the light changed since the map was
    /// drawn); its light box is already written.
    pub shadow: bool,
    /// Post writes the graded target and FXAA the output (prepared: the view has the target).
    pub fxaa: bool,
    /// The post pipeline of this frame's variant (prepared: built if it was missing).
    pub post: wgpu::RenderPipeline,
}

impl FrameCtx<'_> {
    /// Whether `pass` records anything this frame.
    pub fn runs(&self, pass: FramePass) -> bool {
        match pass {
            FramePass::Compute => self.scene.compute.iter().any(|j| j.pending()),
            FramePass::Shadow => self.shadow,
            FramePass::Main | FramePass::Post => true,
            FramePass::Bloom => self.bloom,
            FramePass::Near => !self.lists.list(RenderPass::Near).is_empty(),
            FramePass::Overlays => self.grid || self.bones,
            FramePass::Antialias => self.fxaa_input().is_some(),
        }
    }

    /// Cheap (recording only: every `Queue` write of the frame was made when it was prepared).
    pub fn encode(&self, pass: FramePass, encoder: &mut Recorder) {
        let r = self.renderer;
        let t = &self.view.targets;
        match pass {
            FramePass::Compute => {
                for job in &self.scene.compute {
                    job.encode(encoder);
                }
            }
            FramePass::Shadow => r.shadow.encode(encoder, self.scene),
            FramePass::Main => self.encode_models(
                encoder,
                &[RenderPass::Opaque, RenderPass::Far, RenderPass::Sort],
                true,
            ),
            FramePass::Bloom => {
                r.bloom
                    .encode(encoder, &self.view.bloom, &t.bloom, &t.bloom_scratch)
            }
            FramePass::Near => self.encode_models(encoder, &[RenderPass::Near], false),
            FramePass::Overlays => {
                let mut rpass = self.model_target_pass(encoder, "overlays", false);
                if self.grid {
                    r.grid.draw(
                        &mut rpass,
                        &self.view.frame.bind_group,
                        &self.view.grid,
                        t.samples,
                    );
                }
                if let (true, Some(lines)) = (self.bones, &self.scene.bones) {
                    r.bones
                        .draw(&mut rpass, &self.view.frame.bind_group, lines, t.samples);
                }
            }
            FramePass::Post => {
                let target = match self.fxaa_input() {
                    Some((_, input)) => &input.graded.view,
                    None => &t.output.view,
                };
                PostPass::encode(encoder, &self.post, &self.view.post, target);
            }
            FramePass::Antialias => {
                if let Some((pass, input)) = self.fxaa_input() {
                    pass.encode(encoder, input, &t.output.view);
                }
            }
        }
    }

    /// The FXAA pass and the view's input to it, when this frame uses it.
    fn fxaa_input(&self) -> Option<(&super::fxaa::FxaaPass, &super::fxaa::FxaaBindings)> {
        if !self.fxaa {
            return None;
        }
        Some((self.renderer.fxaa.as_ref()?, self.view.fxaa.as_ref()?))
    }

    /// A render pass on the HDR colour and depth (the multisampled pair resolving into the HDR
    /// target when the frame has MSAA); `clear` starts from a transparent, far-depth frame.
    fn model_target_pass<'e>(
        &self,
        encoder: &'e mut Recorder,
        label: &str,
        clear: bool,
    ) -> CountedRenderPass<'e> {
        let t = &self.view.targets;
        let (color, resolve, depth) = match &t.msaa {
            Some((c, d)) => (&c.view, Some(&t.hdr.view), &d.view),
            None => (&t.hdr.view, None, &t.depth.view),
        };
        encoder.render_pass(&wgpu::RenderPassDescriptor {
            label: Some(label),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: if clear {
                        wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)
                    } else {
                        wgpu::LoadOp::Load
                    },
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations {
                    load: if clear {
                        wgpu::LoadOp::Clear(1.0)
                    } else {
                        wgpu::LoadOp::Load
                    },
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        })
    }

    fn encode_models(&self, encoder: &mut Recorder, passes: &[RenderPass], clear: bool) {
        let r = self.renderer;
        let scene = self.scene;
        let mut pass = self.model_target_pass(encoder, "models", clear);
        pass.set_bind_group(0, &self.view.frame.bind_group, &[]);
        pass.set_bind_group(3, r.shadow.lookup_bind_group(), &[]);
        for p in passes {
            for &i in self.lists.list(*p) {
                let mesh = &scene.meshes[i];
                let Some(mi) = mesh.material else { continue };
                let key = PipelineKey {
                    debug: self.debug,
                    samples: self.view.targets.samples,
                    ..scene.material_state[mi].0
                };
                let Some(pipeline) = r.pipelines.cached(key) else {
                    continue;
                };
                pass.set_pipeline(pipeline);
                pass.set_bind_group(1, &mesh.bind_group, &[]);
                pass.set_bind_group(2, &scene.materials[mi].bind_group, &[]);
                pass.set_vertex_buffer(0, mesh.vertex_buffer.slice(..));
                pass.set_index_buffer(mesh.index_buffer.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            }
        }
    }
}
