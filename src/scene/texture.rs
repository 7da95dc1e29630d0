//! CPU texture data as loaded from PNG, glTF or nutexb.
use super::SceneError;

/// The formats the renderer uploads. sRGB vs linear is a property of the data's format, as in
/// the game; a slot that expects the other one still samples it as stored (see the guide's
/// "Texture Formats" section). The BCn formats are the nutexb ones (material_facts.md 9.4); they
/// upload as they are where the device has BC support and are decoded on the CPU otherwise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TextureFormat {
    Rgba8Unorm,
    Rgba8Srgb,
    Rgba16Float,
    Rgba32Float,
    R8Unorm,
    Bgra8Unorm,
    Bgra8Srgb,
    Bc1Unorm,
    Bc1Srgb,
    Bc2Unorm,
    Bc2Srgb,
    Bc3Unorm,
    Bc3Srgb,
    Bc4Unorm,
    Bc4Snorm,
    Bc5Unorm,
    Bc5Snorm,
    Bc6hUfloat,
    Bc6hSfloat,
    Bc7Unorm,
    Bc7Srgb,
}

impl TextureFormat {
    /// Bytes of one pixel, or of one 4×4 block for the BCn formats.
    pub fn bytes_per_pixel(self) -> usize {
        use TextureFormat::*;
        match self {
            R8Unorm => 1,
            Rgba8Unorm | Rgba8Srgb | Bgra8Unorm | Bgra8Srgb => 4,
            Rgba16Float => 8,
            Rgba32Float => 16,
            Bc1Unorm | Bc1Srgb | Bc4Unorm | Bc4Snorm => 8,
            Bc2Unorm | Bc2Srgb | Bc3Unorm | Bc3Srgb | Bc5Unorm | Bc5Snorm | Bc6hUfloat
            | Bc6hSfloat | Bc7Unorm | Bc7Srgb => 16,
        }
    }

    /// 4 for the block-compressed formats, 1 otherwise.
    pub fn block_size(self) -> u32 {
        if self.is_compressed() {
            4
        } else {
            1
        }
    }

    pub fn is_compressed(self) -> bool {
        use TextureFormat::*;
        !matches!(
            self,
            Rgba8Unorm | Rgba8Srgb | Rgba16Float | Rgba32Float | R8Unorm | Bgra8Unorm | Bgra8Srgb
        )
    }

    /// Whether the GPU decodes the data from sRGB when sampling.
    pub fn is_srgb(self) -> bool {
        use TextureFormat::*;
        matches!(
            self,
            Rgba8Srgb | Bgra8Srgb | Bc1Srgb | Bc2Srgb | Bc3Srgb | Bc7Srgb
        )
    }

    /// Bytes of one mip level of one layer of `w`×`h`×`d` pixels (blocks rounded up).
    pub fn mip_bytes(self, w: u32, h: u32, d: u32) -> usize {
        let b = self.block_size();
        let bw = w.div_ceil(b) as usize;
        let bh = h.div_ceil(b) as usize;
        bw * bh * d as usize * self.bytes_per_pixel()
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextureDimension {
    D2,
    Cube,
    D3,
}

/// Pixel data of every mip of every layer: layer-major, then mip, tightly packed.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureData {
    pub width: u32,
    pub height: u32,
    /// Depth for 3D textures, 6 for cubes, 1 otherwise.
    pub depth_or_layers: u32,
    pub mip_count: u32,
    pub format: TextureFormat,
    pub dimension: TextureDimension,
    pub data: Vec<u8>,
}

impl TextureData {
    /// A single-pixel 2D texture, the cheapest way to express a constant map.
    pub fn solid(rgba: [u8; 4], srgb: bool) -> Self {
        TextureData {
            width: 1,
            height: 1,
            depth_or_layers: 1,
            mip_count: 1,
            format: if srgb {
                TextureFormat::Rgba8Srgb
            } else {
                TextureFormat::Rgba8Unorm
            },
            dimension: TextureDimension::D2,
            data: rgba.to_vec(),
        }
    }

    pub fn from_rgba8(width: u32, height: u32, data: Vec<u8>, srgb: bool) -> Self {
        TextureData {
            width,
            height,
            depth_or_layers: 1,
            mip_count: 1,
            format: if srgb {
                TextureFormat::Rgba8Srgb
            } else {
                TextureFormat::Rgba8Unorm
            },
            dimension: TextureDimension::D2,
            data,
        }
    }

    pub fn is_srgb(&self) -> bool {
        self.format.is_srgb()
    }

    /// Expected byte length for the declared size, mips and layers.
    pub fn expected_len(&self) -> usize {
        let layers = match self.dimension {
            TextureDimension::D3 => 1,
            _ => self.depth_or_layers as usize,
        };
        let mut total = 0;
        for mip in 0..self.mip_count {
            let w = (self.width >> mip).max(1);
            let h = (self.height >> mip).max(1);
            let d = match self.dimension {
                TextureDimension::D3 => (self.depth_or_layers >> mip).max(1),
                _ => 1,
            };
            total += self.format.mip_bytes(w, h, d);
        }
        total * layers
    }
}

impl TextureFormat {
    /// The same format as image_dds names it (its decoders and encoders). Cheap.
    pub fn image_dds_format(self) -> image_dds::ImageFormat {
        use image_dds::ImageFormat as F;
        use TextureFormat as T;
        match self {
            T::Rgba8Unorm => F::Rgba8Unorm,
            T::Rgba8Srgb => F::Rgba8UnormSrgb,
            T::Rgba16Float => F::Rgba16Float,
            T::Rgba32Float => F::Rgba32Float,
            T::R8Unorm => F::R8Unorm,
            T::Bgra8Unorm => F::Bgra8Unorm,
            T::Bgra8Srgb => F::Bgra8UnormSrgb,
            T::Bc1Unorm => F::BC1RgbaUnorm,
            T::Bc1Srgb => F::BC1RgbaUnormSrgb,
            T::Bc2Unorm => F::BC2RgbaUnorm,
            T::Bc2Srgb => F::BC2RgbaUnormSrgb,
            T::Bc3Unorm => F::BC3RgbaUnorm,
            T::Bc3Srgb => F::BC3RgbaUnormSrgb,
            T::Bc4Unorm => F::BC4RUnorm,
            T::Bc4Snorm => F::BC4RSnorm,
            T::Bc5Unorm => F::BC5RgUnorm,
            T::Bc5Snorm => F::BC5RgSnorm,
            T::Bc6hUfloat => F::BC6hRgbUfloat,
            T::Bc6hSfloat => F::BC6hRgbSfloat,
            T::Bc7Unorm => F::BC7RgbaUnorm,
            T::Bc7Srgb => F::BC7RgbaUnormSrgb,
        }
    }
}

impl TextureData {
    /// The same texture decoded to RGBA8 (sRGB kept) or, for BC6H, to RGBA16 float: what a device
    /// without BC support uploads. Costly (CPU decode of every mip and layer).
    pub fn decode(&self) -> Result<TextureData, SceneError> {
        use TextureFormat as T;
        if matches!(
            self.format,
            T::Rgba8Unorm | T::Rgba8Srgb | T::Rgba16Float | T::Rgba32Float
        ) {
            return Ok(self.clone());
        }
        let image_format = self.format.image_dds_format();
        let (depth, layers) = match self.dimension {
            TextureDimension::D3 => (self.depth_or_layers, 1),
            _ => (1, self.depth_or_layers),
        };
        let surface = image_dds::Surface {
            width: self.width,
            height: self.height,
            depth,
            layers,
            mipmaps: self.mip_count,
            image_format,
            data: self.data.as_slice(),
        };
        let decode_error = |source| SceneError::Decode {
            format: self.format,
            source,
        };
        let mut out = self.clone();
        if matches!(self.format, T::Bc6hUfloat | T::Bc6hSfloat) {
            let f = surface.decode_rgbaf32().map_err(decode_error)?;
            out.format = T::Rgba16Float;
            out.data = f
                .data
                .iter()
                .flat_map(|v| half::f16::from_f32(*v).to_le_bytes())
                .collect();
        } else {
            let rgba = surface.decode_rgba8().map_err(decode_error)?;
            out.format = if self.format.is_srgb() {
                T::Rgba8Srgb
            } else {
                T::Rgba8Unorm
            };
            out.data = rgba.data;
        }
        Ok(out)
    }

    /// Width and height of mip `mip`.
    fn mip_size(&self, mip: u32) -> (u32, u32) {
        ((self.width >> mip).max(1), (self.height >> mip).max(1))
    }

    /// Bytes of mip `mip` of one layer (a volume: of all its slices), as the data packs them.
    fn mip_len(&self, mip: u32) -> usize {
        let (w, h) = self.mip_size(mip);
        let depth = if self.dimension == TextureDimension::D3 {
            (self.depth_or_layers >> mip).max(1)
        } else {
            1
        };
        self.format.mip_bytes(w, h, depth)
    }

    /// A small picture of the texture for the editor: the first mip of layer 0 (a cube's +X
    /// face) no bigger than `max` on a side, decoded to RGBA8 (the stored bytes: sRGB data
    /// stays sRGB, as egui shows it), then point-sampled down to `max` when even the last mip
    /// is bigger. Cheap for a texture with mips (one small mip decoded); a texture without
    /// mips decodes its whole first level once.
    pub fn thumbnail(&self, max: u32) -> Result<(u32, u32, Vec<u8>), SceneError> {
        let max = max.max(1);
        let mip = (0..self.mip_count.max(1))
            .find(|&m| {
                let (w, h) = self.mip_size(m);
                w.max(h) <= max
            })
            .unwrap_or(self.mip_count.max(1) - 1);
        let offset: usize = (0..mip).map(|m| self.mip_len(m)).sum();
        let (w, h) = self.mip_size(mip);
        // One slice of a volume: its first.
        let len = self.format.mip_bytes(w, h, 1);
        let bytes = self
            .data
            .get(offset..offset + len)
            .ok_or(SceneError::ShortData {
                format: self.format,
                len: self.data.len(),
            })?;
        let one = TextureData {
            width: w,
            height: h,
            depth_or_layers: 1,
            mip_count: 1,
            format: self.format,
            dimension: TextureDimension::D2,
            data: bytes.to_vec(),
        };
        let rgba = one.base_rgba8()?;
        let (tw, th) = if w.max(h) <= max {
            (w, h)
        } else if w >= h {
            (max, (h * max / w).max(1))
        } else {
            ((w * max / h).max(1), max)
        };
        if (tw, th) == (w, h) {
            return Ok((w, h, rgba));
        }
        let mut out = Vec::with_capacity((tw * th * 4) as usize);
        for y in 0..th {
            for x in 0..tw {
                let (sx, sy) = (x * w / tw, y * h / th);
                let i = ((sy * w + sx) * 4) as usize;
                out.extend_from_slice(rgba.get(i..i + 4).unwrap_or(&[0, 0, 0, 255]));
            }
        }
        Ok((tw, th, out))
    }

    /// Mip 0 of every layer (or the whole volume) as straight RGBA8 bytes, for checks on the
    /// CPU (brightness advice). Costly for block formats.
    pub fn base_rgba8(&self) -> Result<Vec<u8>, SceneError> {
        let d = self.decode()?;
        let layers = match d.dimension {
            TextureDimension::D3 => 1,
            _ => d.depth_or_layers,
        };
        let mut out = Vec::new();
        let mut offset = 0;
        for _ in 0..layers {
            for mip in 0..d.mip_count {
                let len = d.mip_len(mip);
                if mip == 0 {
                    let bytes = d
                        .data
                        .get(offset..offset + len)
                        .ok_or(SceneError::ShortData {
                            format: d.format,
                            len: d.data.len(),
                        })?;
                    match d.format {
                        TextureFormat::Rgba16Float => out.extend(bytes.chunks_exact(2).map(|c| {
                            (half::f16::from_le_bytes([c[0], c[1]])
                                .to_f32()
                                .clamp(0.0, 1.0)
                                * 255.0)
                                .round() as u8
                        })),
                        TextureFormat::Rgba32Float => out.extend(bytes.chunks_exact(4).map(|c| {
                            (f32::from_le_bytes([c[0], c[1], c[2], c[3]]).clamp(0.0, 1.0) * 255.0)
                                .round() as u8
                        })),
                        _ => out.extend_from_slice(bytes),
                    }
                }
                offset += len;
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_thumbnail_is_the_first_small_enough_mip_or_a_point_sampled_first_level() {
        // Mip 0 4×4 red, mip 1 2×2 green: a 2-pixel thumbnail is mip 1 as stored.
        let mut data = [255u8, 0, 0, 255].repeat(16);
        data.extend([0u8, 255, 0, 255].repeat(4));
        let t = TextureData {
            width: 4,
            height: 4,
            depth_or_layers: 1,
            mip_count: 2,
            format: TextureFormat::Rgba8Srgb,
            dimension: TextureDimension::D2,
            data,
        };
        assert_eq!(t.thumbnail(2).unwrap(), (2, 2, [0, 255, 0, 255].repeat(4)));
        assert_eq!(t.thumbnail(8).unwrap().0, 4, "mip 0 when it fits");
        // No mips, 8×4 with a white right half: sampled down to 4×2, the aspect kept.
        let mut px = Vec::new();
        for _y in 0..4 {
            for x in 0..8 {
                px.extend(if x < 4 { [0, 0, 0, 255] } else { [255; 4] });
            }
        }
        let (w, h, small) = TextureData::from_rgba8(8, 4, px, true)
            .thumbnail(4)
            .unwrap();
        assert_eq!((w, h), (4, 2));
        assert_eq!(&small[0..4], &[0, 0, 0, 255]);
        assert_eq!(&small[12..16], &[255; 4]);
    }
}
