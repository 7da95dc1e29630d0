//! Texture upload, the default textures, name resolution and the sampler cache.
use crate::scene::params::{default_texture_rgba, TextureSlot, REPLACE_CUBEMAP};
use crate::scene::{TextureData, TextureDimension, TextureFormat};
use std::collections::HashMap;
use std::sync::Arc;

/// Why texture data could not be uploaded; names the texture.
#[derive(Debug, thiserror::Error)]
pub enum UploadError {
    #[error("texture {label}: empty size {width}x{height}")]
    Empty {
        label: String,
        width: u32,
        height: u32,
    },
    #[error("texture {label}: {got} bytes, expected {want}")]
    Short {
        label: String,
        got: usize,
        want: usize,
    },
    #[error("texture {label}: a cube map needs 6 layers, has {layers}")]
    CubeLayers { label: String, layers: u32 },
    #[error("texture {label}: {source}")]
    Decode {
        label: String,
        #[source]
        source: crate::scene::SceneError,
    },
}

pub struct GpuTexture {
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
    pub dimension: TextureDimension,
    pub mip_count: u32,
}

fn wgpu_format(f: TextureFormat) -> wgpu::TextureFormat {
    use wgpu::TextureFormat as W;
    use TextureFormat as T;
    match f {
        T::Rgba8Unorm => W::Rgba8Unorm,
        T::Rgba8Srgb => W::Rgba8UnormSrgb,
        T::Rgba16Float => W::Rgba16Float,
        T::Rgba32Float => W::Rgba32Float,
        T::R8Unorm => W::R8Unorm,
        T::Bgra8Unorm => W::Bgra8Unorm,
        T::Bgra8Srgb => W::Bgra8UnormSrgb,
        T::Bc1Unorm => W::Bc1RgbaUnorm,
        T::Bc1Srgb => W::Bc1RgbaUnormSrgb,
        T::Bc2Unorm => W::Bc2RgbaUnorm,
        T::Bc2Srgb => W::Bc2RgbaUnormSrgb,
        T::Bc3Unorm => W::Bc3RgbaUnorm,
        T::Bc3Srgb => W::Bc3RgbaUnormSrgb,
        T::Bc4Unorm => W::Bc4RUnorm,
        T::Bc4Snorm => W::Bc4RSnorm,
        T::Bc5Unorm => W::Bc5RgUnorm,
        T::Bc5Snorm => W::Bc5RgSnorm,
        T::Bc6hUfloat => W::Bc6hRgbUfloat,
        T::Bc6hSfloat => W::Bc6hRgbFloat,
        T::Bc7Unorm => W::Bc7RgbaUnorm,
        T::Bc7Srgb => W::Bc7RgbaUnormSrgb,
    }
}

/// Costly (needs a `Device`): creates the texture and uploads every mip and layer.
/// Block-compressed data uploads as is when the device has `TEXTURE_COMPRESSION_BC` and the
/// base size is a whole number of blocks; otherwise it is decoded on the CPU first (slower).
/// Fails when the data does not match its declared size or cannot be decoded.
pub fn upload(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    data: &TextureData,
    label: &str,
) -> Result<GpuTexture, UploadError> {
    let label_owned = || label.to_string();
    if data.width == 0 || data.height == 0 || data.mip_count == 0 || data.depth_or_layers == 0 {
        return Err(UploadError::Empty {
            label: label_owned(),
            width: data.width,
            height: data.height,
        });
    }
    if data.data.len() < data.expected_len() {
        return Err(UploadError::Short {
            label: label_owned(),
            got: data.data.len(),
            want: data.expected_len(),
        });
    }
    if data.dimension == TextureDimension::Cube && data.depth_or_layers != 6 {
        return Err(UploadError::CubeLayers {
            label: label_owned(),
            layers: data.depth_or_layers,
        });
    }
    if data.format.is_compressed() {
        let native = device
            .features()
            .contains(wgpu::Features::TEXTURE_COMPRESSION_BC)
            && data.width.is_multiple_of(4)
            && data.height.is_multiple_of(4)
            && data.dimension != TextureDimension::D3;
        if !native {
            let decoded = data.decode().map_err(|source| UploadError::Decode {
                label: label_owned(),
                source,
            })?;
            return upload(device, queue, &decoded, label);
        }
    }
    let max_mips = 32 - data.width.max(data.height).leading_zeros();
    let mip_count = data.mip_count.min(max_mips);
    let format = wgpu_format(data.format);
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: data.width,
            height: data.height,
            depth_or_array_layers: data.depth_or_layers,
        },
        mip_level_count: mip_count,
        sample_count: 1,
        dimension: if data.dimension == TextureDimension::D3 {
            wgpu::TextureDimension::D3
        } else {
            wgpu::TextureDimension::D2
        },
        format,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let block = data.format.block_size();
    let block_bytes = data.format.bytes_per_pixel() as u32;
    let (layers, is_3d) = match data.dimension {
        TextureDimension::D3 => (1, true),
        _ => (data.depth_or_layers, false),
    };
    let mut offset = 0usize;
    for layer in 0..layers {
        for mip in 0..data.mip_count {
            let w = (data.width >> mip).max(1);
            let h = (data.height >> mip).max(1);
            let d = if is_3d {
                (data.depth_or_layers >> mip).max(1)
            } else {
                1
            };
            let len = data.format.mip_bytes(w, h, d);
            if mip < mip_count {
                // Block formats copy whole blocks: a 2×2 mip of BC7 is one 4×4 block.
                let (bw, bh) = (w.div_ceil(block), h.div_ceil(block));
                queue.write_texture(
                    wgpu::TexelCopyTextureInfo {
                        texture: &texture,
                        mip_level: mip,
                        origin: wgpu::Origin3d {
                            x: 0,
                            y: 0,
                            z: if is_3d { 0 } else { layer },
                        },
                        aspect: wgpu::TextureAspect::All,
                    },
                    &data.data[offset..offset + len],
                    wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(bw * block_bytes),
                        rows_per_image: Some(bh),
                    },
                    wgpu::Extent3d {
                        width: bw * block,
                        height: bh * block,
                        depth_or_array_layers: d,
                    },
                );
            }
            offset += len;
        }
    }
    let view = texture.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(match data.dimension {
            TextureDimension::D2 => wgpu::TextureViewDimension::D2,
            TextureDimension::Cube => wgpu::TextureViewDimension::Cube,
            TextureDimension::D3 => wgpu::TextureViewDimension::D3,
        }),
        ..Default::default()
    });
    Ok(GpuTexture {
        texture,
        view,
        dimension: data.dimension,
        mip_count,
    })
}

/// The textures every material can name without the model folder having them: the
/// `/common/shader/sfxpbs` defaults and `#replace_cubemap`. Built once per renderer.
pub struct DefaultTextures {
    solid: HashMap<[u8; 4], Arc<GpuTexture>>,
    pub stage_cube: Arc<GpuTexture>,
}

impl DefaultTextures {
    /// Costly: uploads the stage cube (a 64×64, 7-mip specular cube from the assets).
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        stage_cube: &TextureData,
    ) -> Result<Self, UploadError> {
        Ok(DefaultTextures {
            solid: HashMap::new(),
            stage_cube: Arc::new(upload(device, queue, stage_cube, "#replace_cubemap")?),
        })
    }

    /// Replaces the stage cube (e.g. `--cubemap`, a stage's reflection cube).
    pub fn set_stage_cube(&mut self, cube: GpuTexture) {
        self.stage_cube = Arc::new(cube);
    }

    /// A 1×1 texture of one colour, created on first use and shared after.
    pub fn solid(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        rgba: [u8; 4],
    ) -> Arc<GpuTexture> {
        self.solid
            .entry(rgba)
            .or_insert_with(|| {
                // Defaults are unorm: they hold data (PRM, NOR), and white/black are the same either way.
                let data = TextureData::solid(rgba, false);
                match upload(device, queue, &data, "default") {
                    Ok(t) => Arc::new(t),
                    // 1×1 uploads cannot fail the size checks above.
                    Err(_) => unreachable_texture(device),
                }
            })
            .clone()
    }

    /// Resolves a material's texture name for a slot (case-insensitive, no extension), falling
    /// back to the slot's default texture when the name is missing, unknown, or of the wrong
    /// dimension. The second value is the warning to show, if any.
    pub fn resolve(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &HashMap<String, Arc<GpuTexture>>,
        name: Option<&str>,
        slot: TextureSlot,
    ) -> (Arc<GpuTexture>, Option<String>) {
        let wanted = name.unwrap_or(slot.default_texture());
        let warning = match self.lookup(device, queue, scene, wanted) {
            // Exactly the slot's dimension: a 3D texture in a 2D slot is as wrong as a cube.
            Some(t) if t.dimension == slot_dimension(slot) => return (t, None),
            Some(t) => format!(
                "texture '{wanted}' in Texture{}: wrong dimension ({:?}); using the default",
                slot.index(),
                t.dimension
            ),
            None => format!(
                "texture '{wanted}' in Texture{} not found; using the default",
                slot.index()
            ),
        };
        let fallback = self.lookup(device, queue, scene, slot.default_texture());
        (
            fallback.unwrap_or_else(|| self.solid(device, queue, [255; 4])),
            Some(warning),
        )
    }

    fn lookup(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &HashMap<String, Arc<GpuTexture>>,
        name: &str,
    ) -> Option<Arc<GpuTexture>> {
        if name.eq_ignore_ascii_case(REPLACE_CUBEMAP) {
            return Some(self.stage_cube.clone());
        }
        let key = texture_key(name);
        if let Some(t) = scene.get(&key) {
            return Some(t.clone());
        }
        default_texture_rgba(&key).map(|rgba| self.solid(device, queue, rgba))
    }
}

/// Lower case, without a `.nutexb` (or other) extension: how names are matched.
pub fn texture_key(name: &str) -> String {
    let lower = name.to_ascii_lowercase();
    match lower.rsplit_once('.') {
        Some((stem, ext)) if !ext.contains('/') && !stem.is_empty() => stem.to_string(),
        _ => lower,
    }
}

fn unreachable_texture(device: &wgpu::Device) -> Arc<GpuTexture> {
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("fallback"),
        size: wgpu::Extent3d {
            width: 1,
            height: 1,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    });
    let view = texture.create_view(&Default::default());
    Arc::new(GpuTexture {
        texture,
        view,
        dimension: TextureDimension::D2,
        mip_count: 1,
    })
}

/// The fields of a material sampler that change the wgpu sampler, as numbers.
type SamplerKey = (u32, u32, u32, u32, u32, u32, Option<u32>);

/// Samplers keyed by the fields that change the wgpu sampler; cheap to look up, costly once.
#[derive(Default)]
pub struct SamplerCache {
    samplers: HashMap<SamplerKey, Arc<wgpu::Sampler>>,
}

impl SamplerCache {
    pub fn get(
        &mut self,
        device: &wgpu::Device,
        s: &ssbh_data::matl_data::SamplerData,
    ) -> Arc<wgpu::Sampler> {
        use ssbh_data::matl_data::{MagFilter, MinFilter, WrapMode};
        let border = border_color(device.features(), s);
        let key = (
            s.wraps as u32,
            s.wrapt as u32,
            s.wrapr as u32,
            s.min_filter as u32,
            s.mag_filter as u32,
            s.max_anisotropy as u32,
            border.map(|b| b as u32),
        );
        self.samplers
            .entry(key)
            .or_insert_with(|| {
                let wrap = |w: WrapMode| match w {
                    WrapMode::Repeat => wgpu::AddressMode::Repeat,
                    WrapMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
                    WrapMode::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
                    // ClampToBorder needs an optional feature; without it edge clamping is
                    // the closest mode.
                    WrapMode::ClampToBorder if border.is_some() => wgpu::AddressMode::ClampToBorder,
                    WrapMode::ClampToBorder => wgpu::AddressMode::ClampToEdge,
                };
                let min = if s.min_filter == MinFilter::Nearest {
                    wgpu::FilterMode::Nearest
                } else {
                    wgpu::FilterMode::Linear
                };
                let mag = if s.mag_filter == MagFilter::Nearest {
                    wgpu::FilterMode::Nearest
                } else {
                    wgpu::FilterMode::Linear
                };
                // Anisotropy needs linear filtering everywhere (also an ssbh_editor rule).
                let aniso = if min == wgpu::FilterMode::Linear && mag == wgpu::FilterMode::Linear {
                    s.max_anisotropy as u16
                } else {
                    1
                };
                Arc::new(device.create_sampler(&wgpu::SamplerDescriptor {
                    label: Some("material sampler"),
                    address_mode_u: wrap(s.wraps),
                    address_mode_v: wrap(s.wrapt),
                    address_mode_w: wrap(s.wrapr),
                    mag_filter: mag,
                    min_filter: min,
                    mipmap_filter: if min == wgpu::FilterMode::Nearest {
                        wgpu::MipmapFilterMode::Nearest
                    } else {
                        wgpu::MipmapFilterMode::Linear
                    },
                    anisotropy_clamp: aniso.max(1),
                    border_color: border,
                    ..Default::default()
                }))
            })
            .clone()
    }
}

/// The border a ClampToBorder sampler returns, when one of its axes uses it and the device
/// can: wgpu offers transparent black, opaque black and opaque white, so the game's RGBA
/// `border_color` takes the nearest (alpha below ½ → transparent black, else by its mean
/// brightness). `None` when no axis clamps to the border or the device lacks the feature.
pub fn border_color(
    features: wgpu::Features,
    s: &ssbh_data::matl_data::SamplerData,
) -> Option<wgpu::SamplerBorderColor> {
    use ssbh_data::matl_data::WrapMode::ClampToBorder;
    let wanted = [s.wraps, s.wrapt, s.wrapr].contains(&ClampToBorder);
    let can = features.contains(
        wgpu::Features::ADDRESS_MODE_CLAMP_TO_BORDER | wgpu::Features::ADDRESS_MODE_CLAMP_TO_ZERO,
    );
    if !(wanted && can) {
        return None;
    }
    let c = &s.border_color;
    Some(if c.a < 0.5 {
        wgpu::SamplerBorderColor::TransparentBlack
    } else if (c.r + c.g + c.b) / 3.0 >= 0.5 {
        wgpu::SamplerBorderColor::OpaqueWhite
    } else {
        wgpu::SamplerBorderColor::OpaqueBlack
    })
}

/// The dimension a material slot binds (shaders/model_bindings.wgsl).
fn slot_dimension(slot: TextureSlot) -> TextureDimension {
    if slot.is_cube() {
        TextureDimension::Cube
    } else {
        TextureDimension::D2
    }
}
