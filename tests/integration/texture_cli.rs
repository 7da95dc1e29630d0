//! `smush-viewer texture` (issue 27, item 3, command-line part): a mip of a layer as a PNG,
//! compared with the bytes the nutexb stores.
use crate::common::temp_dir;
use crate::hostile_input::{bin, run_within, stderr};
use smush_viewer::load::nutexb::{encode_rgba8, write};
use smush_viewer::scene::TextureFormat;
use std::time::Duration;

fn texture(args: &[&std::ffi::OsStr]) -> std::process::Output {
    let mut c = bin();
    c.arg("texture").args(args);
    run_within(c, Duration::from_secs(60))
}

#[test]
fn texture_export_writes_the_stored_mip_and_face() {
    let dir = temp_dir("texture_cli");
    // A 16×16 RGBA8 (lossless) image whose every pixel differs.
    let rgba: Vec<u8> = (0..16 * 16)
        .flat_map(|i| {
            [
                (i % 16 * 16) as u8,
                (i / 16 * 16) as u8,
                (i * 7 % 256) as u8,
                255,
            ]
        })
        .collect();
    let t = encode_rgba8(16, 16, 1, &rgba, TextureFormat::Rgba8Unorm).unwrap();
    assert!(t.mip_count >= 2);
    let file = dir.join("grad.nutexb");
    write(&file, &t).unwrap();
    let out = dir.join("mip0.png");
    let o = texture(&[file.as_os_str(), "-o".as_ref(), out.as_os_str()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("Rgba8Unorm (linear), 16×16"),
        "{}",
        stderr(&o)
    );
    assert_eq!(image::open(&out).unwrap().to_rgba8().into_raw(), rgba);
    // Mip 1 is the stored 8×8 level right after mip 0.
    let out = dir.join("mip1.png");
    let o = texture(&[
        file.as_os_str(),
        "--mip".as_ref(),
        "1".as_ref(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (8, 8));
    assert_eq!(img.into_raw(), t.data[16 * 16 * 4..16 * 16 * 4 + 8 * 8 * 4]);

    // A cube's faces are layers 0–5.
    let faces: Vec<[u8; 4]> = (0..6).map(|f| [f * 40, 255 - f * 40, 7, 255]).collect();
    let data: Vec<u8> = faces.iter().flat_map(|c| c.repeat(8 * 8)).collect();
    let cube = encode_rgba8(8, 8, 6, &data, TextureFormat::Rgba8Unorm).unwrap();
    let file = dir.join("cube.nutexb");
    write(&file, &cube).unwrap();
    let out = dir.join("face3.png");
    let o = texture(&[
        file.as_os_str(),
        "--layer".as_ref(),
        "3".as_ref(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("6 cube faces"), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgba8();
    assert!(
        img.pixels().all(|p| p.0 == faces[3]),
        "{:?}",
        img.get_pixel(0, 0)
    );

    // What the texture lacks is exit 2, naming what it has.
    let o = texture(&[
        file.as_os_str(),
        "--layer".as_ref(),
        "6".as_ref(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("layer 6 does not exist: the texture has 6 (0..5)"),
        "{}",
        stderr(&o)
    );
    let o = texture(&[
        dir.join("missing.nutexb").as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
}
