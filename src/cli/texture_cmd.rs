//! `smush-viewer texture FILE.nutexb -o OUT.png [--mip N] [--layer N]`: one mip of one layer
//! (cube face) of a texture as a PNG, with the texture's format, size, mips and layers on
//! stderr. The bytes are written as stored: an sRGB texture's PNG is sRGB, a linear one
//! (NOR, PRM) holds its raw values. No GPU.
use clap::Args;
use std::io::Write;
use std::path::PathBuf;

#[derive(Args, Debug, Clone)]
pub struct TextureArgs {
    /// The texture (.nutexb).
    pub input: PathBuf,
    /// The PNG to write (`-`: standard output).
    #[arg(short, long)]
    pub output: PathBuf,
    /// The mip level (0 = full size).
    #[arg(long, default_value_t = 0)]
    pub mip: u32,
    /// The array layer; a cube map's faces are 0–5 (+X −X +Y −Y +Z −Z).
    #[arg(long, default_value_t = 0)]
    pub layer: u32,
}

/// Exit codes: 0 written, 1 the file cannot be read or decoded, 2 a mip or layer it lacks.
pub fn run(args: TextureArgs) -> i32 {
    let t = match crate::load::nutexb::read(&args.input) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    let srgb = if t.format.is_srgb() { "sRGB" } else { "linear" };
    eprintln!(
        "{}: {:?} ({srgb}), {}×{}, {} mip(s), {} {}",
        args.input.display(),
        t.format,
        t.width,
        t.height,
        t.mip_count,
        t.depth_or_layers,
        match t.dimension {
            crate::scene::TextureDimension::Cube => "cube faces",
            crate::scene::TextureDimension::D3 => "depth slices",
            crate::scene::TextureDimension::D2 => "layer(s)",
        }
    );
    use crate::load::texture_export::{decode_level, ExportError};
    let img = match decode_level(&t, args.layer, args.mip) {
        Ok(i) => i,
        Err(e @ (ExportError::Mip { .. } | ExportError::Layer { .. })) => {
            eprintln!("error: {}: {e}", args.input.display());
            return 2;
        }
        Err(e) => {
            eprintln!("error: {}: {e}", args.input.display());
            return 1;
        }
    };
    let mut png = Vec::new();
    if let Err(e) = img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png) {
        eprintln!("error: {}: {e}", args.output.display());
        return 1;
    }
    let written = crate::load::save::StreamingFile::create(&args.output).and_then(|mut f| {
        f.write_all(&png)
            .map_err(|e| crate::Error::file(&args.output, format!("cannot write: {e}")))?;
        f.commit()
    });
    match written {
        Ok(()) => {
            eprintln!(
                "wrote {} (mip {}, layer {}, {}×{})",
                args.output.display(),
                args.mip,
                args.layer,
                img.width(),
                img.height()
            );
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
