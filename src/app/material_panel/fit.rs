//! Fitting a material to its program: add what it reads, remove what it never reads.
use crate::scene::Material;
use crate::shader_db::Program;

/// Adds every parameter the program reads and the material lacks (no-effect defaults).
pub fn add_missing(m: &mut Material, program: Option<&Program>) {
    let Some(p) = program else { return };
    let mut full = m.clone();
    crate::load::program_params::fill_program_params(&mut full);
    for i in 0..m.vectors.len() {
        if p.reads_vector(i) && m.vectors[i].is_none() {
            m.vectors[i] = full.vectors[i];
        }
    }
    for i in 0..m.floats.len() {
        if p.reads_float(i) && m.floats[i].is_none() {
            m.floats[i] = full.floats[i];
        }
    }
    for i in 0..m.booleans.len() {
        if p.reads_boolean(i) && m.booleans[i].is_none() {
            m.booleans[i] = full.booleans[i];
        }
    }
    for i in 0..m.textures.len() {
        if p.reads_texture(i) && m.textures[i].is_none() {
            m.textures[i] = full.textures[i].clone();
            m.samplers[i] = m.samplers[i].clone().or(full.samplers[i].clone());
        }
    }
    if m.blend_state.is_none() {
        m.blend_state = full.blend_state;
    }
    if m.rasterizer_state.is_none() {
        m.rasterizer_state = full.rasterizer_state;
    }
}

/// Removes the parameters the program never reads.
pub fn remove_unused(m: &mut Material, program: Option<&Program>) {
    let Some(p) = program else { return };
    for i in 0..m.vectors.len() {
        if !p.reads_vector(i) {
            m.vectors[i] = None;
        }
    }
    for i in 0..m.floats.len() {
        if !p.reads_float(i) {
            m.floats[i] = None;
        }
    }
    for i in 0..m.booleans.len() {
        if !p.reads_boolean(i) {
            m.booleans[i] = None;
        }
    }
    for i in 0..m.textures.len() {
        if !p.reads_texture(i) {
            m.textures[i] = None;
            m.samplers[i] = None;
        }
    }
}
