//! Writes N small glTF models (a UV sphere with one material each, varying colour, metalness
//! and roughness) into a folder: `cargo run --example make_gltf_batch -- OUT_DIR N`.
//! The benchmarks use it for batch throughput; it is also a quick way to get test input.
// Test and tool code: a panic here is a failed run, not a crash in front of a user.
#![allow(clippy::unwrap_used, clippy::expect_used)]
use std::io::Write;

/// Positions, map1 UVs and u16 indices of the library's demo sphere (unit radius).
fn sphere(segments: u32, rings: u32) -> (Vec<[f32; 3]>, Vec<[f32; 2]>, Vec<u16>) {
    let m = smush_viewer::load::demo::sphere("s", glam::Vec3::ZERO, 1.0, segments, rings);
    let uv = m
        .uv(smush_viewer::scene::UvSet::Map1)
        .unwrap_or_default()
        .iter()
        .map(|u| u.to_array())
        .collect();
    (
        m.positions.iter().map(|p| p.to_array()).collect(),
        uv,
        m.indices.iter().map(|&i| i as u16).collect(),
    )
}

fn main() -> std::io::Result<()> {
    let mut args = std::env::args().skip(1);
    let dir = std::path::PathBuf::from(args.next().unwrap_or_else(|| "gltf_batch".into()));
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(100);
    std::fs::create_dir_all(&dir)?;
    let (p, uv, idx) = sphere(24, 12);
    let mut bin = Vec::new();
    for v in &p {
        v.iter()
            .for_each(|c| bin.extend_from_slice(&c.to_le_bytes()));
    }
    let normals_at = bin.len();
    for v in &p {
        v.iter()
            .for_each(|c| bin.extend_from_slice(&c.to_le_bytes()));
    }
    let uv_at = bin.len();
    for v in &uv {
        v.iter()
            .for_each(|c| bin.extend_from_slice(&c.to_le_bytes()));
    }
    let idx_at = bin.len();
    idx.iter()
        .for_each(|i| bin.extend_from_slice(&i.to_le_bytes()));
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    for i in 0..n {
        let h = i as f32 / n.max(1) as f32;
        let json = format!(
            r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2}},"indices":3,"material":0}}]}}],
"materials":[{{"name":"body","pbrMetallicRoughness":{{"baseColorFactor":[{r},{g},{b},1],"metallicFactor":{m},"roughnessFactor":{ro}}}}}],
"buffers":[{{"byteLength":{len}}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{nl}}},{{"buffer":0,"byteOffset":{normals_at},"byteLength":{nl}}},{{"buffer":0,"byteOffset":{uv_at},"byteLength":{ul}}},{{"buffer":0,"byteOffset":{idx_at},"byteLength":{il}}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":{vc},"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]}},{{"bufferView":1,"componentType":5126,"count":{vc},"type":"VEC3"}},{{"bufferView":2,"componentType":5126,"count":{vc},"type":"VEC2"}},{{"bufferView":3,"componentType":5123,"count":{ic},"type":"SCALAR"}}]}}"#,
            r = 0.3 + 0.5 * h,
            g = 0.6 - 0.4 * h,
            b = 0.4,
            m = (i % 2) as f32,
            ro = 0.2 + 0.6 * ((i / 2) % 4) as f32 / 3.0,
            len = bin.len(),
            nl = p.len() * 12,
            ul = uv.len() * 8,
            il = idx.len() * 2,
            vc = p.len(),
            ic = idx.len(),
        );
        let mut j = json.into_bytes();
        while j.len() % 4 != 0 {
            j.push(b' ');
        }
        let total = 12 + 8 + j.len() + 8 + bin.len();
        let mut f = std::fs::File::create(dir.join(format!("model_{i:03}.glb")))?;
        f.write_all(b"glTF")?;
        f.write_all(&2u32.to_le_bytes())?;
        f.write_all(&(total as u32).to_le_bytes())?;
        f.write_all(&(j.len() as u32).to_le_bytes())?;
        f.write_all(b"JSON")?;
        f.write_all(&j)?;
        f.write_all(&(bin.len() as u32).to_le_bytes())?;
        f.write_all(b"BIN\0")?;
        f.write_all(&bin)?;
    }
    println!("wrote {n} models to {}", dir.display());
    Ok(())
}
