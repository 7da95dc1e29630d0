//! Environment images for `render --cubemap FILE`, the input of the specular cube prefilter
//! (`render::prefilter`). Panoramas: `.hdr` (Radiance RGBE, linear) or `.png`/`.jpg` (sRGB,
//! LDR), equirectangular. Cube maps: `.dds` with 6 layers (any format image_dds
//! decodes, BC6H included; only mip 0 is used, its mips are rebuilt by prefiltering).
use crate::error::{Error, Result};
use crate::scene::{TextureData, TextureDimension, TextureFormat};
use std::path::Path;

#[derive(Debug, Clone)]
pub enum Environment {
    /// Equirectangular 2D image.
    Panorama(TextureData),
    /// Six square faces, +X −X +Y −Y +Z −Z.
    Cube(TextureData),
}

/// Reads an environment file. Errors name the file and the reason.
pub fn load(path: &Path) -> Result<Environment> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    match ext.as_deref() {
        Some("hdr") => {
            let img = image::open(path).map_err(|e| Error::file(path, e))?.to_rgba32f();
            let (w, h) = img.dimensions();
            check_panorama(path, w, h)?;
            let data = bytemuck::cast_slice(img.as_raw()).to_vec();
            Ok(Environment::Panorama(TextureData {
                width: w,
                height: h,
                depth_or_layers: 1,
                mip_count: 1,
                format: TextureFormat::Rgba32Float,
                dimension: TextureDimension::D2,
                data,
            }))
        }
        Some("png") | Some("jpg") | Some("jpeg") => {
            let img = image::open(path).map_err(|e| Error::file(path, e))?.to_rgba8();
            let (w, h) = img.dimensions();
            check_panorama(path, w, h)?;
            Ok(Environment::Panorama(TextureData::from_rgba8(
                w,
                h,
                img.into_raw(),
                true,
            )))
        }
        Some("dds") => {
            let file = std::fs::File::open(path).map_err(|e| Error::file(path, e))?;
            let dds = image_dds::ddsfile::Dds::read(std::io::BufReader::new(file))
                .map_err(|e| Error::file(path, format!("not a readable DDS file: {e}")))?;
            cube_from_dds(path, &dds)
        }
        Some("exr") => Err(Error::file(
            path,
            "OpenEXR is not supported; convert the panorama to Radiance .hdr",
        )),
        _ => Err(Error::file(
            path,
            "unsupported environment file (expected .hdr, .png or .jpg panoramas, or .dds cube maps)",
        )),
    }
}

fn check_panorama(path: &Path, w: u32, h: u32) -> Result<()> {
    if w < 2 || h < 1 {
        return Err(Error::file(path, format!("panorama is only {w}x{h}")));
    }
    if w != 2 * h {
        // Still usable (the mapping stretches), but a user likely passed the wrong image.
        log::warn!(
            "{}: {w}x{h} is not 2:1; read as equirectangular anyway",
            path.display()
        );
    }
    Ok(())
}

fn cube_from_dds(path: &Path, dds: &image_dds::ddsfile::Dds) -> Result<Environment> {
    let surface = image_dds::Surface::from_dds(dds)
        .map_err(|e| Error::file(path, format!("unsupported DDS data: {e}")))?;
    let rgba = surface
        .decode_rgbaf32()
        .map_err(|e| Error::file(path, format!("cannot decode: {e}")))?;
    if rgba.layers != 6 || rgba.width != rgba.height || rgba.depth != 1 {
        return Err(Error::file(
            path,
            format!(
                "not a cube map: {}x{}x{} with {} layers (need 6 square layers)",
                rgba.width, rgba.height, rgba.depth, rgba.layers
            ),
        ));
    }
    // Keep only mip 0 of each layer.
    let face = (rgba.width * rgba.height * 4) as usize;
    let mut per_layer = 0usize;
    for m in 0..rgba.mipmaps {
        per_layer += (((rgba.width >> m).max(1)) * ((rgba.height >> m).max(1)) * 4) as usize;
    }
    let mut data = Vec::with_capacity(face * 6 * 4);
    for layer in 0..6 {
        let start = layer * per_layer;
        let texels = rgba
            .data
            .get(start..start + face)
            .ok_or_else(|| Error::file(path, "cube data shorter than its header says"))?;
        data.extend_from_slice(bytemuck::cast_slice(texels));
    }
    Ok(Environment::Cube(TextureData {
        width: rgba.width,
        height: rgba.height,
        depth_or_layers: 6,
        mip_count: 1,
        format: TextureFormat::Rgba32Float,
        dimension: TextureDimension::Cube,
        data,
    }))
}
