//! Fitting a material's parameter set to its program.
use crate::scene::material::default_sampler;
use crate::scene::params::{boolean_default, float_default, vector_default, TextureSlot};
use crate::scene::Material;
use crate::shader_db::{ParamKind, ShaderDatabase};

/// Makes a material hold exactly the parameters its program reads: missing ones get the
/// no-effect default (textures: the slot default), ones the program never reads are removed.
/// A material whose program is not in the table is left as it is.
pub fn fill_program_params(m: &mut Material) {
    let Some(p) = ShaderDatabase::get().program(&m.shader.program) else {
        return;
    };
    for i in 0..m.vectors.len() {
        m.vectors[i] = if p.reads_vector(i) {
            Some(m.vectors[i].unwrap_or(vector_default(i)))
        } else {
            None
        };
    }
    for i in 0..m.floats.len() {
        m.floats[i] = if p.reads_float(i) {
            Some(m.floats[i].unwrap_or(float_default(i)))
        } else {
            None
        };
    }
    for i in 0..m.booleans.len() {
        m.booleans[i] = if p.reads_boolean(i) {
            Some(m.booleans[i].unwrap_or(boolean_default(i)))
        } else {
            None
        };
    }
    for i in 0..m.textures.len() {
        if p.reads_texture(i) {
            if m.textures[i].is_none() {
                m.textures[i] = TextureSlot::from_index(i).map(|s| s.default_texture().to_string());
            }
            if m.samplers[i].is_none() {
                m.samplers[i] = Some(default_sampler(
                    TextureSlot::from_index(i).is_some_and(|s| s.is_cube()),
                ));
            }
        } else {
            m.textures[i] = None;
            m.samplers[i] = None;
        }
    }
    if p.params.iter().any(|q| q.kind == ParamKind::BlendState) && m.blend_state.is_none() {
        m.blend_state = Some(Default::default());
    }
    if p.params
        .iter()
        .any(|q| q.kind == ParamKind::RasterizerState)
        && m.rasterizer_state.is_none()
    {
        m.rasterizer_state = Some(Default::default());
    }
}
