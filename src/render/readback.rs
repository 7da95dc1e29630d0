//! Copies a target back to the CPU.
use super::targets::Target;
use crate::error::{Error, Result};

/// Costly: copies an RGBA8 or RGBA16F target into a mapped buffer and waits for the GPU.
/// Returns tightly packed rows.
pub fn read_target(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    target: &Target,
    bytes_per_pixel: u32,
) -> Result<Vec<u8>> {
    let unpadded = target.width * bytes_per_pixel;
    let padded =
        unpadded.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = crate::gpu::counters::buffer(
        device,
        &wgpu::BufferDescriptor {
            label: Some("readback"),
            size: (padded * target.height) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        },
    );
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: &target.texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(target.height),
            },
        },
        wgpu::Extent3d {
            width: target.width,
            height: target.height,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let data = map_buffer(device, &buffer)?;
    let mut out = Vec::with_capacity((unpadded * target.height) as usize);
    for row in data.chunks(padded as usize).take(target.height as usize) {
        out.extend_from_slice(&row[..unpadded as usize]);
    }
    Ok(out)
}

/// Decodes RGBA16F bytes into f32 pixels.
pub fn decode_rgba16f(bytes: &[u8]) -> Vec<[f32; 4]> {
    bytes
        .chunks_exact(8)
        .map(|c| {
            let h = |i: usize| half::f16::from_le_bytes([c[i], c[i + 1]]).to_f32();
            [h(0), h(2), h(4), h(6)]
        })
        .collect()
}

/// Costly: maps a `MAP_READ` buffer whose copy was already submitted, waits for the GPU and
/// returns its bytes.
pub fn map_buffer(device: &wgpu::Device, buffer: &wgpu::Buffer) -> Result<Vec<u8>> {
    let slice = buffer.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| Error::Device(e.to_string()))?;
    rx.recv()
        .map_err(|e| Error::Device(e.to_string()))?
        .map_err(|e| Error::Device(format!("readback map failed: {e}")))?;
    let data = slice
        .get_mapped_range()
        .map_err(|e| Error::Device(format!("readback: {e}")))?
        .to_vec();
    buffer.unmap();
    Ok(data)
}
