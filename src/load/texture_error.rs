//! Why a texture file (a nutexb, a LUT, an environment image) cannot be used: typed causes
//! without the path; [`super::LoadError::Texture`] adds the file. One line each (binrw's
//! many-line traces go through [`one_line`]).
use crate::error_text::one_line;
use crate::scene::{SceneError, TextureDimension, TextureFormat};

/// A nutexb's footer size (bytes).
pub const NUTEXB_FOOTER: usize = 112;

#[derive(Debug, thiserror::Error)]
pub enum TextureError {
    #[error("{len} bytes is too short for a nutexb (the footer alone is {NUTEXB_FOOTER})")]
    TooShort { len: usize },
    #[error("not a nutexb file (no ' XNT' footer)")]
    NoFooter,
    #[error("implausible size {width}x{height}x{depth}")]
    Size { width: u32, height: u32, depth: u32 },
    #[error("implausible mip count {0}")]
    MipCount(u32),
    #[error("{0} array layers (only 1, or 6 for a cube map, are supported)")]
    Layers(u32),
    #[error("{}", one_line(.0))]
    Nutexb(#[source] binrw::Error),
    #[error("a cube map with depth > 1")]
    CubeDepth,
    #[error("cannot deswizzle: {0}")]
    Deswizzle(#[source] tegra_swizzle::SwizzleError),
    #[error("cannot swizzle: {0}")]
    Swizzle(#[source] tegra_swizzle::SwizzleError),
    #[error("image data is {got} bytes, the footer says {want}")]
    ShortData { got: usize, want: usize },
    #[error("{0:?} has no nutexb format")]
    NoNutexbFormat(TextureFormat),
    #[error("cannot write: {}", one_line(.0))]
    Write(#[source] binrw::Error),
    #[error("encoding to {0:?} is not offered")]
    NotEncodable(TextureFormat),
    #[error("cannot encode: {0}")]
    Encode(#[source] image_dds::error::SurfaceError),
    #[error(transparent)]
    Decode(#[from] SceneError),
    #[error("{0}")]
    Image(#[from] image::ImageError),
    #[error("size {width}x{height}, expected {want}x{want}")]
    WrongSize { width: u32, height: u32, want: u32 },
    #[error("a LUT strip must be 256×16 pixels, this one is {width}×{height}")]
    StripSize { width: u32, height: u32 },
    /// A `.cube` file's syntax, as our own parser words it (`load::lut::read_cube`).
    #[error("{0}")]
    CubeSyntax(String),
    #[error(
        "a colour grading LUT must be a 16x16x16 3D texture, this is {width}x{height}x{depth} \
         ({dimension:?})"
    )]
    LutSize {
        width: u32,
        height: u32,
        depth: u32,
        dimension: TextureDimension,
    },
    #[error("not a cube map ({dimension:?}, {layers} layers)")]
    NotACube {
        dimension: TextureDimension,
        layers: u32,
    },
    #[error("a cube map's faces must be square; this one's are {width}×{height}")]
    CubeNotSquare { width: u32, height: u32 },
    #[error("a 3D texture is not an environment (expected a cube map or a panorama)")]
    NotAnEnvironment,
    #[error("OpenEXR is not supported; convert the panorama to Radiance .hdr")]
    Exr,
    #[error(
        "unsupported environment file (expected an .hdr, .png or .jpg equirectangular panorama)"
    )]
    UnsupportedEnvironment,
    #[error("panorama is only {width}x{height}")]
    PanoramaTooSmall { width: u32, height: u32 },
}

#[cfg(test)]
mod tests {
    use super::TextureError;
    use crate::load::{environment, lut, nutexb, LoadError};
    use crate::Error;

    fn temp(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("smush_texture_error_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    }

    /// Each texture file's cause is typed, and the message stays one line naming the path.
    #[test]
    fn texture_file_errors_carry_a_typed_cause_and_name_the_path() {
        let short = temp("short.nutexb", b"12345");
        let e = nutexb::read(&short).unwrap_err();
        assert!(
            matches!(
                &e,
                Error::Load(LoadError::Texture {
                    source: TextureError::TooShort { len: 5 },
                    ..
                })
            ),
            "{e:?}"
        );
        assert_eq!(
            e.to_string(),
            format!(
                "{}: 5 bytes is too short for a nutexb (the footer alone is 112)",
                short.display()
            )
        );
        let no_footer = temp("zeros.nutexb", &[0; 200]);
        assert!(matches!(
            nutexb::read(&no_footer),
            Err(Error::Load(LoadError::Texture {
                source: TextureError::NoFooter,
                ..
            }))
        ));

        let mut png = Vec::new();
        image::RgbaImage::new(4, 4)
            .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .unwrap();
        let strip = temp("small.png", &png);
        let e = lut::load(&strip).unwrap_err();
        assert!(
            matches!(
                &e,
                Error::Load(LoadError::Texture {
                    source: TextureError::StripSize {
                        width: 4,
                        height: 4
                    },
                    ..
                })
            ),
            "{e:?}"
        );
        assert!(e.to_string().starts_with(&strip.display().to_string()));
        let not_png = temp("garbage.png", b"not a png");
        assert!(matches!(
            lut::load(&not_png),
            Err(Error::Load(LoadError::Texture {
                source: TextureError::Image(_),
                ..
            }))
        ));

        let exr = temp("sky.exr", b"");
        let e = environment::load(&exr).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "{}: OpenEXR is not supported; convert the panorama to Radiance .hdr",
                exr.display()
            )
        );
        let missing = exr.with_file_name("missing.cube");
        assert!(matches!(
            lut::load(&missing),
            Err(Error::Load(LoadError::NotFound { .. }))
        ));
        for e in [e, lut::load(&missing).unwrap_err()] {
            assert_eq!(e.to_string().lines().count(), 1, "{e}");
        }
    }
}
