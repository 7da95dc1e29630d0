//! One mip level of one layer (or cube face) of a texture, decoded to RGBA8 on the CPU with
//! image_dds: what `smush-viewer texture FILE.nutexb -o OUT.png --mip N --layer N` writes.
//! Costly for large BCn textures (a CPU decode of the whole chain), no GPU.
use super::texture_error::TextureError;
use crate::scene::TextureData;

/// Why a level cannot be exported.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error("mip {mip} does not exist: the texture has {count} (0..{})", count - 1)]
    Mip { mip: u32, count: u32 },
    #[error("layer {layer} does not exist: the texture has {count} (0..{})", count - 1)]
    Layer { layer: u32, count: u32 },
    #[error("cannot decode: {0}")]
    Decode(#[from] image_dds::error::SurfaceError),
    #[error(transparent)]
    Texture(#[from] TextureError),
}

/// Mip `mip` of layer `layer` (a cube's faces are layers 0–5: +X −X +Y −Y +Z −Z; a 3D
/// texture's first depth slice) as an RGBA8 image, the bytes as stored (sRGB data stays sRGB).
pub fn decode_level(
    t: &TextureData,
    layer: u32,
    mip: u32,
) -> Result<image::RgbaImage, ExportError> {
    let cube_or_array = t.dimension != crate::scene::TextureDimension::D3;
    let (layers, depth) = if cube_or_array {
        (t.depth_or_layers.max(1), 1)
    } else {
        (1, t.depth_or_layers.max(1))
    };
    if mip >= t.mip_count.max(1) {
        return Err(ExportError::Mip {
            mip,
            count: t.mip_count.max(1),
        });
    }
    if layer >= layers {
        return Err(ExportError::Layer {
            layer,
            count: layers,
        });
    }
    let surface = image_dds::Surface {
        width: t.width,
        height: t.height,
        depth,
        layers,
        mipmaps: t.mip_count.max(1),
        image_format: t.format.image_dds_format(),
        data: &t.data[..],
    };
    let rgba = surface.decode_layers_mipmaps_rgba8(layer..layer + 1, mip..mip + 1)?;
    let level = rgba.get(0, 0, 0).unwrap_or(&[]).to_vec();
    image::RgbaImage::from_raw(rgba.width, rgba.height, level).ok_or(ExportError::Mip {
        mip,
        count: t.mip_count.max(1),
    })
}
