//! Specular cube prefiltering on the GPU (shaders/prefilter.wgsl): from a cube map or an
//! equirectangular panorama, build the cube the game expects in Texture7 (guide, Specular Cube):
//! 64×64, 7 mips, mip `i` the GGX-filtered environment for the roughness whose RoughnessToLod is
//! `i` ([`crate::twin::prefilter::lod_to_roughness`]). Mip 0 is the sharp reflection: its
//! roughness (≈ 0.067, α ≈ 0.0045) gives a lobe narrower than one 64² texel, so no GGX is run.
//!
//! Steps, all compute dispatches in one pass: the source becomes an Rgba16Float cube (a cube's
//! mip 0 is uploaded as is, a panorama is resampled at 2×2 samples per texel), its mip chain is
//! built by 2×2 box averages, then each output mip takes [`SAMPLE_COUNT`] GGX importance
//! samples per texel, each read from the source mip matching its solid angle. The CPU twin is
//! [`crate::twin::prefilter`].
use super::error::RenderError;
use crate::error::Result;
use crate::gpu::textures::GpuTexture;
use crate::scene::settings::srgb_to_linear;
use crate::scene::{TextureData, TextureDimension, TextureFormat};

/// Output face size (mip 0), as stage cubes are (guide, Specular Cube → Limitations).
pub const BASE_SIZE: u32 = 64;
/// 64 → 1: one mip per RoughnessToLod step.
pub const MIP_COUNT: u32 = 7;
/// GGX samples per output texel.
pub const SAMPLE_COUNT: u32 = 256;
/// Largest source face a panorama is resampled to (a cube source keeps its own size).
pub const MAX_SOURCE_SIZE: u32 = 512;
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
use crate::shader_interface::layouts::PREFILTER;
use crate::shader_interface::registry;

/// The dispatch block (shaders/prefilter.wgsl, generated).
use crate::shader_interface::bindings::prefilter::PrefilterParams as Params;

/// The three compute pipelines. Creating it is costly (shader compile); each prefilter call
/// then creates two textures and records ~20 dispatches.
pub struct Prefilter {
    /// Group 0: parameters + output level; groups 1–3: each pipeline's inputs.
    out_layout: wgpu::BindGroupLayout,
    equirect_layout: wgpu::BindGroupLayout,
    down_layout: wgpu::BindGroupLayout,
    prefilter_layout: wgpu::BindGroupLayout,
    prefilter: wgpu::ComputePipeline,
    equirect: wgpu::ComputePipeline,
    down: wgpu::ComputePipeline,
    sampler: wgpu::Sampler,
}

impl Prefilter {
    /// Costly (needs a `Device`): compiles the registry's `prefilter` program (three compute
    /// pipelines).
    pub fn new(device: &wgpu::Device) -> Self {
        Self::from_modules(device, &registry::ProgramModules::builtin())
    }

    /// Costly: as [`Prefilter::new`], with the `prefilter` program's module from `modules`
    /// ([`super::Renderer::prefilter`] passes the hot-reloaded one).
    pub fn from_modules(device: &wgpu::Device, modules: &registry::ProgramModules) -> Self {
        let module = modules.module(device, &PREFILTER);
        let groups: [wgpu::BindGroupLayout; 4] =
            std::array::from_fn(|g| PREFILTER.bind_group_layout(device, g as u32));
        let refs: Vec<&wgpu::BindGroupLayout> = groups.iter().collect();
        let pipeline = |name: &str, entry_point: &str| {
            let pl = registry::pipeline_layout(device, &PREFILTER, name, &refs);
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry_point),
                layout: Some(&pl),
                module: &module,
                entry_point: Some(entry_point),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("prefilter source"),
            // Panoramas wrap around horizontally; cube sampling ignores the address modes.
            address_mode_u: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        let prefilter = pipeline("prefilter", "prefilter");
        let equirect = pipeline("equirect", "equirect_to_cube");
        let down = pipeline("downsample", "downsample");
        let [out_layout, equirect_layout, down_layout, prefilter_layout] = groups;
        Prefilter {
            prefilter,
            equirect,
            down,
            out_layout,
            equirect_layout,
            down_layout,
            prefilter_layout,
            sampler,
        }
    }

    /// Costly: prefilters a cube map (6 square layers, any format; only its mip 0 is read,
    /// sRGB data is linearised). Returns the 64×64, 7-mip Rgba16Float cube.
    pub fn from_cube(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        cube: &TextureData,
    ) -> Result<GpuTexture> {
        if cube.dimension != TextureDimension::Cube || cube.depth_or_layers != 6 {
            return Err(RenderError::NotACube {
                dimension: cube.dimension,
                layers: cube.depth_or_layers,
            }
            .into());
        }
        if cube.width != cube.height || cube.width == 0 {
            return Err(RenderError::NotSquare {
                width: cube.width,
                height: cube.height,
            }
            .into());
        }
        check_size(device, cube.width)?;
        let size = cube.width;
        let mut bytes = Vec::new();
        for layer in 0..6 {
            for px in mip0_linear(cube, layer)? {
                bytes.extend(
                    px.iter()
                        .flat_map(|c| half::f16::from_f32(*c).to_le_bytes()),
                );
            }
        }
        let source = source_texture(device, size);
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &source,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &bytes,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(size * 8),
                rows_per_image: Some(size),
            },
            wgpu::Extent3d {
                width: size,
                height: size,
                depth_or_array_layers: 6,
            },
        );
        let mut encoder = device.create_command_encoder(&Default::default());
        let out = self.encode(device, &mut encoder, &source, size, None);
        queue.submit([encoder.finish()]);
        Ok(out)
    }

    /// Costly: prefilters an equirectangular panorama (2D, any format, usually 2:1; u = 0.5
    /// looks toward −Z, v = 0 up). The source cube face is the panorama width / 4 rounded up to
    /// a power of two, clamped to 16..[`MAX_SOURCE_SIZE`].
    pub fn from_equirect(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        image: &TextureData,
    ) -> Result<GpuTexture> {
        if image.dimension != TextureDimension::D2 || image.width < 2 || image.height < 1 {
            return Err(RenderError::NotAPanorama {
                dimension: image.dimension,
                width: image.width,
                height: image.height,
            }
            .into());
        }
        let limit = device.limits().max_texture_dimension_2d;
        if image.width > limit || image.height > limit {
            return Err(RenderError::PanoramaTooLarge {
                width: image.width,
                height: image.height,
                limit,
            }
            .into());
        }
        let pixels = mip0_linear(image, 0)?;
        let half_data: Vec<u8> = pixels
            .iter()
            .flat_map(|p| p.iter().flat_map(|c| half::f16::from_f32(*c).to_le_bytes()))
            .collect();
        let panorama = TextureData {
            width: image.width,
            height: image.height,
            depth_or_layers: 1,
            mip_count: 1,
            format: TextureFormat::Rgba16Float,
            dimension: TextureDimension::D2,
            data: half_data,
        };
        let panorama = crate::gpu::textures::upload(device, queue, &panorama, "panorama")
            .map_err(RenderError::from)?;
        let size = (image.width / 4)
            .next_power_of_two()
            .clamp(16, MAX_SOURCE_SIZE);
        let source = source_texture(device, size);
        let mut encoder = device.create_command_encoder(&Default::default());
        let out = self.encode(device, &mut encoder, &source, size, Some(&panorama.view));
        queue.submit([encoder.finish()]);
        Ok(out)
    }

    /// Records the source preparation (panorama → cube mip 0 when `panorama` is given), the
    /// source mip chain and the 7 output mips.
    fn encode(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        source: &wgpu::Texture,
        size: u32,
        panorama: Option<&wgpu::TextureView>,
    ) -> GpuTexture {
        let source_mips = source.mip_level_count();
        let output = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("prefiltered specular cube"),
            size: wgpu::Extent3d {
                width: BASE_SIZE,
                height: BASE_SIZE,
                depth_or_array_layers: 6,
            },
            mip_level_count: MIP_COUNT,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::STORAGE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let level_view = |t: &wgpu::Texture, mip: u32| {
            t.create_view(&wgpu::TextureViewDescriptor {
                dimension: Some(wgpu::TextureViewDimension::D2Array),
                base_mip_level: mip,
                mip_level_count: Some(1),
                ..Default::default()
            })
        };
        let params = |p: Params| {
            use wgpu::util::DeviceExt;
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("prefilter params"),
                contents: bytemuck::bytes_of(&p),
                usage: wgpu::BufferUsages::STORAGE,
            })
        };
        let base = Params {
            size,
            sample_count: SAMPLE_COUNT,
            plain: 0,
            _pad: 0,
            roughness: 0.0,
            source_size: size as f32,
            source_mips: source_mips as f32,
            _pad_tail: 0.0,
        };
        // Group 0 of one dispatch: its parameters and the level it writes.
        let out_group = |p: Params, target: &wgpu::TextureView| {
            let buffer = params(p);
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("prefilter output"),
                layout: &self.out_layout,
                entries: &[
                    bind(0, buffer.as_entire_binding()),
                    bind(1, wgpu::BindingResource::TextureView(target)),
                ],
            })
        };
        // (pipeline, group 0, input group index, input bind group, face size) per dispatch.
        let mut steps: Vec<(
            &wgpu::ComputePipeline,
            wgpu::BindGroup,
            u32,
            wgpu::BindGroup,
            u32,
        )> = Vec::new();
        if let Some(panorama) = panorama {
            let target = level_view(source, 0);
            let inputs = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("equirect to cube"),
                layout: &self.equirect_layout,
                entries: &[
                    bind(0, wgpu::BindingResource::TextureView(panorama)),
                    bind(1, wgpu::BindingResource::Sampler(&self.sampler)),
                ],
            });
            steps.push((&self.equirect, out_group(base, &target), 1, inputs, size));
        }
        for mip in 1..source_mips {
            let s = (size >> mip).max(1);
            let (src, dst) = (level_view(source, mip - 1), level_view(source, mip));
            let inputs = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("cube downsample"),
                layout: &self.down_layout,
                entries: &[bind(0, wgpu::BindingResource::TextureView(&src))],
            });
            let out = out_group(Params { size: s, ..base }, &dst);
            steps.push((&self.down, out, 2, inputs, s));
        }
        let source_view = source.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::Cube),
            ..Default::default()
        });
        // Every output mip reads the same source cube: one bind group for all of them.
        let inputs = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("prefilter"),
            layout: &self.prefilter_layout,
            entries: &[
                bind(0, wgpu::BindingResource::TextureView(&source_view)),
                bind(1, wgpu::BindingResource::Sampler(&self.sampler)),
            ],
        });
        for mip in 0..MIP_COUNT {
            let s = BASE_SIZE >> mip;
            let p = Params {
                size: s,
                plain: (mip == 0) as u32,
                roughness: crate::twin::prefilter::lod_to_roughness(mip as f32),
                ..base
            };
            let dst = level_view(&output, mip);
            steps.push((&self.prefilter, out_group(p, &dst), 3, inputs.clone(), s));
        }
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("prefilter"),
                timestamp_writes: None,
            });
            for (pipeline, out, group, inputs, s) in &steps {
                pass.set_pipeline(pipeline);
                pass.set_bind_group(0, out, &[]);
                pass.set_bind_group(*group, inputs, &[]);
                pass.dispatch_workgroups(s.div_ceil(8), s.div_ceil(8), 6);
            }
        }
        let view = output.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::Cube),
            ..Default::default()
        });
        GpuTexture {
            texture: output,
            view,
            dimension: TextureDimension::Cube,
            mip_count: MIP_COUNT,
        }
    }
}

fn bind(binding: u32, resource: wgpu::BindingResource<'_>) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry { binding, resource }
}

fn check_size(device: &wgpu::Device, size: u32) -> Result<()> {
    let limit = device.limits().max_texture_dimension_2d;
    if size > limit {
        return Err(RenderError::CubeTooLarge { size, limit }.into());
    }
    Ok(())
}

/// The source cube: Rgba16Float, full mip chain, sampled and written by the compute passes.
fn source_texture(device: &wgpu::Device, size: u32) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some("prefilter source"),
        size: wgpu::Extent3d {
            width: size,
            height: size,
            depth_or_array_layers: 6,
        },
        mip_level_count: 32 - size.leading_zeros(),
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: FORMAT,
        usage: wgpu::TextureUsages::TEXTURE_BINDING
            | wgpu::TextureUsages::STORAGE_BINDING
            | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    })
}

/// Mip 0 of one layer as linear RGBA f32 (sRGB data decoded, alpha kept).
pub fn mip0_linear(data: &TextureData, layer: u32) -> Result<Vec<[f32; 4]>> {
    // Block-compressed and other formats are decoded to RGBA first.
    let decoded = data.decode()?;
    let data = &decoded;
    if !matches!(
        data.format,
        TextureFormat::Rgba8Unorm
            | TextureFormat::Rgba8Srgb
            | TextureFormat::Rgba16Float
            | TextureFormat::Rgba32Float
    ) {
        return Err(RenderError::Texels(data.format).into());
    }
    if data.data.len() < data.expected_len() {
        return Err(RenderError::ShortTexture {
            got: data.data.len(),
            want: data.expected_len(),
        }
        .into());
    }
    let bpp = data.format.bytes_per_pixel();
    let layer_len = data.expected_len() / data.depth_or_layers.max(1) as usize;
    let start = layer as usize * layer_len;
    let count = (data.width * data.height) as usize;
    let bytes = &data.data[start..start + count * bpp];
    let f32_at = |c: &[u8], i: usize| f32::from_le_bytes([c[i], c[i + 1], c[i + 2], c[i + 3]]);
    Ok(bytes
        .chunks_exact(bpp)
        .map(|c| match data.format {
            TextureFormat::Rgba8Unorm => std::array::from_fn(|i| c[i] as f32 / 255.0),
            TextureFormat::Rgba8Srgb => std::array::from_fn(|i| {
                let v = c[i] as f32 / 255.0;
                if i == 3 {
                    v
                } else {
                    srgb_to_linear(v)
                }
            }),
            TextureFormat::Rgba16Float => {
                std::array::from_fn(|i| half::f16::from_le_bytes([c[2 * i], c[2 * i + 1]]).to_f32())
            }
            TextureFormat::Rgba32Float => std::array::from_fn(|i| f32_at(c, 4 * i)),
            // Excluded above.
            _ => [0.0; 4],
        })
        // f16 holds up to 65504; clamp so very bright suns stay finite.
        .map(|p: [f32; 4]| {
            p.map(|v| {
                if v.is_finite() {
                    v.clamp(0.0, 65504.0)
                } else {
                    0.0
                }
            })
        })
        .collect())
}

/// Costly: reads one mip of an Rgba16Float cube back, as 6 faces of row-major RGBA f32 pixels
/// (faces +X −X +Y −Y +Z −Z). For tests and tools.
pub fn read_cube_mip(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    cube: &GpuTexture,
    mip: u32,
) -> Result<Vec<Vec<[f32; 4]>>> {
    if cube.texture.format() != FORMAT || mip >= cube.texture.mip_level_count() {
        return Err(RenderError::CubeMip(mip).into());
    }
    let size = (cube.texture.width() >> mip).max(1);
    let unpadded = size * 8;
    let padded =
        unpadded.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("cube readback"),
        size: (padded * size * 6) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: &cube.texture,
            mip_level: mip,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(size),
            },
        },
        wgpu::Extent3d {
            width: size,
            height: size,
            depth_or_array_layers: 6,
        },
    );
    queue.submit([encoder.finish()]);
    let bytes = super::readback::map_buffer(device, &buffer)?;
    let rows: Vec<&[u8]> = bytes
        .chunks(padded as usize)
        .map(|r| &r[..unpadded as usize])
        .collect();
    Ok(rows
        .chunks(size as usize)
        .take(6)
        .map(|face| super::readback::decode_rgba16f(&face.concat()))
        .collect())
}

impl Prefilter {
    /// Costly: prefilters whichever kind of environment was loaded.
    pub fn from_environment(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        env: &crate::load::environment::Environment,
    ) -> Result<GpuTexture> {
        use crate::load::environment::Environment;
        match env {
            Environment::Panorama(t) => self.from_equirect(device, queue, t),
            Environment::Cube(t) => self.from_cube(device, queue, t),
        }
    }
}
