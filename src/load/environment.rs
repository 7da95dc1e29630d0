//! Environment images for `render --cubemap FILE`, the input of the specular cube prefilter
//! (`render::prefilter`). Panoramas: `.hdr` (Radiance RGBE, linear) or `.png`/`.jpg` (sRGB,
//! LDR), equirectangular. Cube maps in memory ([`Environment::Cube`], e.g. a decoded nutexb)
//! go straight to `Prefilter::from_cube`; a `.nutexb` cube map (6 layers, any format, BCn
//! decoded) is one too, and a 2D `.nutexb` is read as a panorama.
use super::{LoadError, TextureError};
use crate::error::Result;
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
        Some("nutexb") => {
            let t = crate::load::nutexb::read(path)?;
            if t.dimension == TextureDimension::Cube {
                Ok(Environment::Cube(t))
            } else if t.dimension == TextureDimension::D2 {
                check_panorama(path, t.width, t.height)?;
                Ok(Environment::Panorama(
                    t.decode().map_err(LoadError::texture(path))?,
                ))
            } else {
                Err(LoadError::texture(path)(TextureError::NotAnEnvironment).into())
            }
        }
        Some("hdr") => {
            crate::limits::IMAGE.check(path)?;
            let img = image::open(path)
                .map_err(LoadError::texture(path))?
                .to_rgba32f();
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
            crate::limits::IMAGE.check(path)?;
            let img = image::open(path)
                .map_err(LoadError::texture(path))?
                .to_rgba8();
            let (w, h) = img.dimensions();
            check_panorama(path, w, h)?;
            Ok(Environment::Panorama(TextureData::from_rgba8(
                w,
                h,
                img.into_raw(),
                true,
            )))
        }
        Some("exr") => Err(LoadError::texture(path)(TextureError::Exr).into()),
        _ => Err(LoadError::texture(path)(TextureError::UnsupportedEnvironment).into()),
    }
}

fn check_panorama(path: &Path, w: u32, h: u32) -> Result<()> {
    if w < 2 || h < 1 {
        return Err(LoadError::texture(path)(TextureError::PanoramaTooSmall {
            width: w,
            height: h,
        })
        .into());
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
