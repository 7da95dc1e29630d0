//! Data embedded in the binary: the default stage cube (from Smush-Material-Research, MIT,
//! assets/LICENSE-Smush-Material-Research.txt).
use super::{LoadError, TextureError};
use crate::error::Result;
use crate::scene::{TextureData, TextureDimension, TextureFormat};

macro_rules! face {
    ($f:literal) => {
        [
            include_bytes!(concat!("../../assets/stage_cube/f", $f, "_m0.png")).as_slice(),
            include_bytes!(concat!("../../assets/stage_cube/f", $f, "_m1.png")).as_slice(),
            include_bytes!(concat!("../../assets/stage_cube/f", $f, "_m2.png")).as_slice(),
            include_bytes!(concat!("../../assets/stage_cube/f", $f, "_m3.png")).as_slice(),
            include_bytes!(concat!("../../assets/stage_cube/f", $f, "_m4.png")).as_slice(),
            include_bytes!(concat!("../../assets/stage_cube/f", $f, "_m5.png")).as_slice(),
            include_bytes!(concat!("../../assets/stage_cube/f", $f, "_m6.png")).as_slice(),
        ]
    };
}

const STAGE_CUBE: [[&[u8]; 7]; 6] = [
    face!("0"),
    face!("1"),
    face!("2"),
    face!("3"),
    face!("4"),
    face!("5"),
];

/// The 64×64, 7-mip specular cube used for `#replace_cubemap` (faces +X −X +Y −Y +Z −Z).
/// The PNGs are 8-bit exports and are read as sRGB.
pub fn stage_cube() -> Result<TextureData> {
    let mut data = Vec::new();
    for (f, face) in STAGE_CUBE.iter().enumerate() {
        for (m, png) in face.iter().enumerate() {
            let what = || format!("stage cube face {f} mip {m}");
            let img = image::load_from_memory_with_format(png, image::ImageFormat::Png)
                .map_err(|e| LoadError::Builtin {
                    what: what(),
                    source: e.into(),
                })?
                .to_rgba8();
            let expected = 64u32 >> m;
            if img.width() != expected || img.height() != expected {
                return Err(LoadError::Builtin {
                    what: what(),
                    source: TextureError::WrongSize {
                        width: img.width(),
                        height: img.height(),
                        want: expected,
                    },
                }
                .into());
            }
            data.extend_from_slice(img.as_raw());
        }
    }
    Ok(TextureData {
        width: 64,
        height: 64,
        depth_or_layers: 6,
        mip_count: 7,
        // Linear data, as the game's BC6H specular cubes are: each face's 1×1 mip is the mean
        // of its 64×64 mip in raw bytes (within 1 of 255), which sRGB-decoded texels are not
        // (up to 20% off). Read as sRGB it had 37:1 contrast instead of 5.5:1 (issue 12).
        format: TextureFormat::Rgba8Unorm,
        dimension: TextureDimension::Cube,
        data,
    })
}
