//! CPU texture data as loaded from PNG, glTF or nutexb.

/// The formats the renderer uploads. sRGB vs linear is a property of the data's format, as in
/// the game; a slot that expects the other one still samples it as stored (see the guide's
/// "Texture Formats" section).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextureFormat {
    Rgba8Unorm,
    Rgba8Srgb,
    Rgba16Float,
    Rgba32Float,
}

impl TextureFormat {
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            TextureFormat::Rgba8Unorm | TextureFormat::Rgba8Srgb => 4,
            TextureFormat::Rgba16Float => 8,
            TextureFormat::Rgba32Float => 16,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextureDimension {
    D2,
    Cube,
    D3,
}

/// Pixel data of every mip of every layer: layer-major, then mip, tightly packed.
#[derive(Debug, Clone)]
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
        self.format == TextureFormat::Rgba8Srgb
    }

    /// Expected byte length for the declared size, mips and layers.
    pub fn expected_len(&self) -> usize {
        let layers = match self.dimension {
            TextureDimension::D3 => 1,
            _ => self.depth_or_layers as usize,
        };
        let mut total = 0;
        for mip in 0..self.mip_count {
            let w = (self.width >> mip).max(1) as usize;
            let h = (self.height >> mip).max(1) as usize;
            let d = match self.dimension {
                TextureDimension::D3 => (self.depth_or_layers >> mip).max(1) as usize,
                _ => 1,
            };
            total += w * h * d * self.format.bytes_per_pixel();
        }
        total * layers
    }
}
