//! Size-dependent render targets, recreated only when the output size changes.
use crate::gpu::{DEPTH_FORMAT, HDR_FORMAT, OUTPUT_FORMAT};

pub struct Target {
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
    pub width: u32,
    pub height: u32,
}

impl Target {
    /// A multisampled render attachment (MSAA colour or depth).
    pub fn multisampled(
        device: &wgpu::Device,
        label: &str,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: samples,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        Target {
            texture,
            view,
            width,
            height,
        }
    }

    pub fn new(
        device: &wgpu::Device,
        label: &str,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
        usage: wgpu::TextureUsages,
    ) -> Self {
        Self::with_view_formats(device, label, width, height, format, usage, &[])
    }

    /// Costly (needs a `Device`): as [`Target::new`], also viewable in `view_formats`.
    pub fn with_view_formats(
        device: &wgpu::Device,
        label: &str,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
        usage: wgpu::TextureUsages,
        view_formats: &[wgpu::TextureFormat],
    ) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats,
        });
        let view = texture.create_view(&Default::default());
        Target {
            texture,
            view,
            width,
            height,
        }
    }
}

/// The HDR colour, depth, output and bloom chain for one output size.
pub struct FrameTargets {
    pub hdr: Target,
    pub depth: Target,
    pub output: Target,
    /// The output viewed as plain `Rgba8Unorm`: the sRGB-encoded bytes read as they are, which
    /// is what egui expects of a texture it shows (the viewer's viewport).
    pub output_display: wgpu::TextureView,
    /// 1/4 (threshold), 1/8, 1/16, 1/32, 1/64 (blur levels), and 1/4 again (combined), of
    /// the game's 1080-row frame: see [`bloom_level_size`].
    pub bloom: Vec<Target>,
    /// The separable bloom passes' halfway targets: [`bloom_scratch_sizes`].
    pub bloom_scratch: Vec<Target>,
    /// MSAA colour and depth when `samples` > 1 (anti-aliasing, alpha-to-coverage); model
    /// passes resolve into `hdr` before bloom and post read it.
    pub msaa: Option<(Target, Target)>,
    pub samples: u32,
}

impl FrameTargets {
    /// Costly (needs a `Device`).
    pub fn new(device: &wgpu::Device, width: u32, height: u32, samples: u32) -> Self {
        use wgpu::TextureUsages as U;
        let rt = U::RENDER_ATTACHMENT | U::TEXTURE_BINDING | U::COPY_SRC | U::COPY_DST;
        let mut bloom = Vec::new();
        for (i, d) in [4, 8, 16, 32, 64, 4].into_iter().enumerate() {
            let (w, h) = bloom_level_size(width, height, d);
            bloom.push(Target::new(
                device,
                &format!("bloom{i}"),
                w,
                h,
                HDR_FORMAT,
                rt,
            ));
        }
        let bloom_scratch = bloom_scratch_sizes(width, height)
            .into_iter()
            .enumerate()
            .map(|(i, (w, h))| {
                Target::new(device, &format!("bloom half {i}"), w, h, HDR_FORMAT, rt)
            })
            .collect();
        let output = Target::with_view_formats(
            device,
            "output",
            width,
            height,
            OUTPUT_FORMAT,
            rt,
            &[wgpu::TextureFormat::Rgba8Unorm],
        );
        let output_display = output.texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(wgpu::TextureFormat::Rgba8Unorm),
            ..Default::default()
        });
        FrameTargets {
            hdr: Target::new(device, "hdr", width, height, HDR_FORMAT, rt),
            depth: Target::new(
                device,
                "depth",
                width,
                height,
                DEPTH_FORMAT,
                U::RENDER_ATTACHMENT,
            ),
            output,
            output_display,
            bloom,
            bloom_scratch,
            msaa: (samples > 1).then(|| {
                (
                    Target::multisampled(device, "hdr msaa", width, height, HDR_FORMAT, samples),
                    Target::multisampled(
                        device,
                        "depth msaa",
                        width,
                        height,
                        DEPTH_FORMAT,
                        samples,
                    ),
                )
            }),
            samples,
        }
    }
}

/// The game's frame height: the bloom chain is sized for it.
pub const BLOOM_REFERENCE_HEIGHT: u32 = 1080;

/// The size of the bloom level at 1/`divisor` of a 1080-row frame with the output's aspect
/// (1/4: 270 rows; 1/64: 16 rows, as the reference viewer's chain at 1080p), whatever the output
/// size. The blur of each level is a few of its texels wide, so a chain sized from the output
/// drew glows that covered a different share of the picture at every size (and clamped level
/// sizes made them pop); sized like this, a highlight blooms in a 512² thumbnail as it does at
/// 1080p in the game. Widths are capped at 4096.
pub fn bloom_level_size(width: u32, height: u32, divisor: u32) -> (u32, u32) {
    let h = (BLOOM_REFERENCE_HEIGHT / divisor).max(1);
    let aspect = width.max(1) as f64 / height.max(1) as f64;
    let w = (h as f64 * aspect).round().clamp(1.0, 4096.0) as u32;
    (w, h)
}

/// The separable bloom passes' halfway targets, in the order they are used: for blur level
/// 1–4, its own width × its source level's height (filtered along x, not yet along y); then for
/// the upsamples into level 3, 2, 1, the finer level's width × the coarser level's height.
pub fn bloom_scratch_sizes(width: u32, height: u32) -> [(u32, u32); 7] {
    let level = |k: u32| bloom_level_size(width, height, 4 << k);
    let across = |w: u32, h: u32| (level(w).0, level(h).1);
    [
        across(1, 0),
        across(2, 1),
        across(3, 2),
        across(4, 3),
        across(3, 4),
        across(2, 3),
        across(1, 2),
    ]
}
