//! `*.nutexb` textures (the nutexb crate) ↔ [`TextureData`]. Reading deswizzles every layer and
//! mip; BCn data stays compressed (sRGB vs unorm comes from the format, as in the game). Six
//! layers make a cube map (faces +X −X +Y −Y +Z −Z), a depth above 1 a 3D texture (LUTs).
use super::error::LoadError;
use super::texture_error::{TextureError, NUTEXB_FOOTER as FOOTER_SIZE};
use crate::error::Result;
use crate::scene::{TextureData, TextureDimension, TextureFormat};
use nutexb::{NutexbFile, NutexbFormat};
use std::io::Cursor;
use std::path::Path;

/// Largest width, height or depth accepted: the game's textures stay far below it, and a
/// corrupt footer must not make us allocate gigabytes.
const MAX_SIZE: u32 = 16384;

fn to_format(f: NutexbFormat) -> TextureFormat {
    use NutexbFormat as N;
    use TextureFormat as T;
    match f {
        N::R8Unorm => T::R8Unorm,
        N::R8G8B8A8Unorm => T::Rgba8Unorm,
        N::R8G8B8A8Srgb => T::Rgba8Srgb,
        N::R32G32B32A32Float => T::Rgba32Float,
        N::B8G8R8A8Unorm => T::Bgra8Unorm,
        N::B8G8R8A8Srgb => T::Bgra8Srgb,
        N::BC1Unorm => T::Bc1Unorm,
        N::BC1Srgb => T::Bc1Srgb,
        N::BC2Unorm => T::Bc2Unorm,
        N::BC2Srgb => T::Bc2Srgb,
        N::BC3Unorm => T::Bc3Unorm,
        N::BC3Srgb => T::Bc3Srgb,
        N::BC4Unorm => T::Bc4Unorm,
        N::BC4Snorm => T::Bc4Snorm,
        N::BC5Unorm => T::Bc5Unorm,
        N::BC5Snorm => T::Bc5Snorm,
        N::BC6Ufloat => T::Bc6hUfloat,
        N::BC6Sfloat => T::Bc6hSfloat,
        N::BC7Unorm => T::Bc7Unorm,
        N::BC7Srgb => T::Bc7Srgb,
    }
}

fn from_format(f: TextureFormat) -> Option<NutexbFormat> {
    use NutexbFormat as N;
    use TextureFormat as T;
    Some(match f {
        T::R8Unorm => N::R8Unorm,
        T::Rgba8Unorm => N::R8G8B8A8Unorm,
        T::Rgba8Srgb => N::R8G8B8A8Srgb,
        T::Rgba32Float => N::R32G32B32A32Float,
        T::Bgra8Unorm => N::B8G8R8A8Unorm,
        T::Bgra8Srgb => N::B8G8R8A8Srgb,
        T::Bc1Unorm => N::BC1Unorm,
        T::Bc1Srgb => N::BC1Srgb,
        T::Bc2Unorm => N::BC2Unorm,
        T::Bc2Srgb => N::BC2Srgb,
        T::Bc3Unorm => N::BC3Unorm,
        T::Bc3Srgb => N::BC3Srgb,
        T::Bc4Unorm => N::BC4Unorm,
        T::Bc4Snorm => N::BC4Snorm,
        T::Bc5Unorm => N::BC5Unorm,
        T::Bc5Snorm => N::BC5Snorm,
        T::Bc6hUfloat => N::BC6Ufloat,
        T::Bc6hSfloat => N::BC6Sfloat,
        T::Bc7Unorm => N::BC7Unorm,
        T::Bc7Srgb => N::BC7Srgb,
        T::Rgba16Float => return None,
    })
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    b.get(at..at + 4)
        .map(|s| u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
        .unwrap_or(0)
}

/// Checks the footer's sizes before the nutexb crate allocates anything from them.
fn check_footer(bytes: &[u8]) -> std::result::Result<(), TextureError> {
    if bytes.len() < FOOTER_SIZE {
        return Err(TextureError::TooShort { len: bytes.len() });
    }
    let f = &bytes[bytes.len() - FOOTER_SIZE..];
    if &f[0..4] != b" XNT" {
        return Err(TextureError::NoFooter);
    }
    let (w, h, d) = (u32_at(f, 68), u32_at(f, 72), u32_at(f, 76));
    let (mips, layers) = (u32_at(f, 88), u32_at(f, 96));
    if w == 0 || h == 0 || d == 0 || w > MAX_SIZE || h > MAX_SIZE || d > MAX_SIZE {
        return Err(TextureError::Size {
            width: w,
            height: h,
            depth: d,
        });
    }
    if mips == 0 || mips > 16 {
        return Err(TextureError::MipCount(mips));
    }
    if layers != 1 && layers != 6 {
        return Err(TextureError::Layers(layers));
    }
    Ok(())
}

/// Parses nutexb bytes. The error says what is wrong, without the path (callers add it).
pub fn parse(bytes: &[u8]) -> std::result::Result<TextureData, TextureError> {
    check_footer(bytes)?;
    let file = NutexbFile::read(&mut Cursor::new(bytes)).map_err(TextureError::Nutexb)?;
    to_texture(&file)
}

/// Converts a parsed nutexb: deswizzles and checks the data size.
pub fn to_texture(file: &NutexbFile) -> std::result::Result<TextureData, TextureError> {
    let f = &file.footer;
    let dimension = if f.layer_count == 6 {
        TextureDimension::Cube
    } else if f.depth > 1 {
        TextureDimension::D3
    } else {
        TextureDimension::D2
    };
    if dimension == TextureDimension::Cube && f.depth > 1 {
        return Err(TextureError::CubeDepth);
    }
    let data = file.deswizzled_data().map_err(TextureError::Deswizzle)?;
    let tex = TextureData {
        width: f.width,
        height: f.height,
        depth_or_layers: if dimension == TextureDimension::D3 {
            f.depth
        } else {
            f.layer_count
        },
        mip_count: f.mipmap_count,
        format: to_format(f.image_format),
        dimension,
        data,
    };
    if tex.data.len() < tex.expected_len() {
        return Err(TextureError::ShortData {
            got: tex.data.len(),
            want: tex.expected_len(),
        });
    }
    Ok(tex)
}

/// Reads a `.nutexb` file. Errors name the file.
pub fn read(path: &Path) -> Result<TextureData> {
    let bytes = crate::limits::TEXTURE.read(path)?;
    Ok(parse(&bytes).map_err(LoadError::texture(path))?)
}

/// Builds a (swizzled, as the game stores it) nutexb from texture data.
pub fn from_texture(
    data: &TextureData,
    name: &str,
) -> std::result::Result<NutexbFile, TextureError> {
    let image_format = from_format(data.format).ok_or(TextureError::NoNutexbFormat(data.format))?;
    let (depth, layers) = match data.dimension {
        TextureDimension::D3 => (data.depth_or_layers, 1),
        _ => (1, data.depth_or_layers),
    };
    NutexbFile::from_surface(
        nutexb::Surface {
            width: data.width,
            height: data.height,
            depth,
            image_data: data.data.as_slice(),
            mipmap_count: data.mip_count,
            layer_count: layers,
            image_format,
        },
        name,
    )
    .map_err(TextureError::Swizzle)
}

/// Writes texture data as a `.nutexb`; the footer name is the file stem.
pub fn write(path: &Path, data: &TextureData) -> Result<()> {
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let file = from_texture(data, &name).map_err(LoadError::texture(path))?;
    Ok(file
        .write_to_file(path)
        .map_err(|e| LoadError::texture(path)(TextureError::Write(e)))?)
}

/// Encodes RGBA8 layers (1, or 6 cube faces, each `width`×`height`, tightly packed) to
/// `format` with a full mip chain, through image_dds. Costly (BC encoding on the CPU).
pub fn encode_rgba8(
    width: u32,
    height: u32,
    layers: u32,
    rgba: &[u8],
    format: TextureFormat,
) -> std::result::Result<TextureData, TextureError> {
    use image_dds::ImageFormat as F;
    use TextureFormat as T;
    let image_format = match format {
        T::Rgba8Unorm => F::Rgba8Unorm,
        T::Rgba8Srgb => F::Rgba8UnormSrgb,
        T::Bc1Unorm => F::BC1RgbaUnorm,
        T::Bc1Srgb => F::BC1RgbaUnormSrgb,
        T::Bc3Unorm => F::BC3RgbaUnorm,
        T::Bc3Srgb => F::BC3RgbaUnormSrgb,
        T::Bc4Unorm => F::BC4RUnorm,
        T::Bc5Unorm => F::BC5RgUnorm,
        T::Bc7Unorm => F::BC7RgbaUnorm,
        T::Bc7Srgb => F::BC7RgbaUnormSrgb,
        other => return Err(TextureError::NotEncodable(other)),
    };
    let surface = image_dds::SurfaceRgba8 {
        width,
        height,
        depth: 1,
        layers,
        mipmaps: 1,
        data: rgba,
    }
    .encode(
        image_format,
        image_dds::Quality::Fast,
        image_dds::Mipmaps::GeneratedAutomatic,
    )
    .map_err(TextureError::Encode)?;
    Ok(TextureData {
        width,
        height,
        depth_or_layers: layers,
        mip_count: surface.mipmaps,
        format,
        dimension: if layers == 6 {
            TextureDimension::Cube
        } else {
            TextureDimension::D2
        },
        data: surface.data,
    })
}
