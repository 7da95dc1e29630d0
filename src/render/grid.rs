//! The floor grid overlay (shaders/grid.wgsl): the y = 0 plane around the orbit target, one
//! triangle (no seam), drawn after the model passes against the scene's depth, so models hide it. Not the game's; the
//! viewer's View → Floor grid and `render --grid` turn it on.
use crate::scene::Camera;
use crate::shader_interface::layouts::GRID;
use crate::shader_interface::registry;
use std::collections::HashMap;

/// The grid block (shaders/grid.wgsl, generated).
pub use crate::shader_interface::bindings::grid::GridUniforms;

impl GridUniforms {
    /// The plane seen by `camera`: faded out at four view distances from the target, minor
    /// lines a power of ten of the distance apart (so lines neither vanish nor crowd). Cheap.
    pub fn new(camera: &Camera) -> Self {
        let radius = (camera.distance * 4.0).max(1.0);
        let spacing = 10f32.powf((camera.distance.max(1e-3) / 10.0).log10().floor());
        GridUniforms {
            center: [camera.target.x, 0.0, camera.target.z, radius],
            params: [spacing, 0.8, 0.0, 0.0],
        }
    }
}

/// One view's grid block and its bind group.
pub struct GridBindings {
    pub(super) buffer: wgpu::Buffer,
    pub(super) bind_group: wgpu::BindGroup,
}

pub struct GridPass {
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    grid_layout: wgpu::BindGroupLayout,
    /// One pipeline per sample count (the frame is multisampled when a material needs it).
    pipelines: HashMap<u32, wgpu::RenderPipeline>,
}

impl GridPass {
    /// Costly: the module and layouts; pipelines are built on first use per sample count.
    /// `frame_layout` is the model program's group 0 (the view's frame bind group).
    pub fn new(device: &wgpu::Device, frame_layout: &wgpu::BindGroupLayout) -> Self {
        Self::from_modules(device, frame_layout, &registry::ProgramModules::builtin())
    }

    /// Costly: as [`GridPass::new`], with the `grid` program's module from `modules` (shader
    /// hot reload).
    pub fn from_modules(
        device: &wgpu::Device,
        frame_layout: &wgpu::BindGroupLayout,
        modules: &registry::ProgramModules,
    ) -> Self {
        let grid_layout = GRID.bind_group_layout(device, 1);
        let layout =
            registry::pipeline_layout(device, &GRID, "grid", &[frame_layout, &grid_layout]);
        GridPass {
            module: modules.module(device, &GRID),
            layout,
            grid_layout,
            pipelines: HashMap::new(),
        }
    }

    /// Costly: a view's grid block.
    pub fn bindings(&self, device: &wgpu::Device) -> GridBindings {
        let (buffer, bind_group) = crate::gpu::counters::block_bind_group(
            device,
            "grid",
            &self.grid_layout,
            std::mem::size_of::<GridUniforms>() as u64,
        );
        GridBindings { buffer, bind_group }
    }

    /// Cheap: how many pipelines [`Self::prepare`] has built.
    pub fn built(&self) -> usize {
        self.pipelines.len()
    }

    /// Costly the first time for a sample count (pipeline compile), cheap after.
    pub fn prepare(&mut self, device: &wgpu::Device, samples: u32) {
        if self.pipelines.contains_key(&samples) {
            return;
        }
        let state = super::overlay::OverlayState {
            label: "grid",
            topology: wgpu::PrimitiveTopology::TriangleList,
            depth_compare: wgpu::CompareFunction::LessEqual,
            blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
        };
        let p = super::overlay::pipeline(device, &self.layout, &self.module, &state, samples);
        self.pipelines.insert(samples, p);
    }

    /// Cheap: records the grid into an open model-target pass (after [`Self::prepare`]).
    pub fn draw(
        &self,
        pass: &mut super::recorder::CountedRenderPass,
        frame: &wgpu::BindGroup,
        view: &GridBindings,
        samples: u32,
    ) {
        let Some(pipeline) = self.pipelines.get(&samples) else {
            return;
        };
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, frame, &[]);
        pass.set_bind_group(1, &view.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}
