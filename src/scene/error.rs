//! What goes wrong with scene data: names and values typed by a user (debug modes, colours,
//! masks), meshes whose attributes do not fit, textures that cannot be decoded.
use super::TextureFormat;

#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("unknown debug mode '{given}'; one of: {known}")]
    UnknownDebugMode { given: String, known: String },
    #[error("unknown transition '{0}'; one of ink, metal-box, gold, ditto")]
    UnknownTransition(String),
    #[error("channel mask '{0}': use letters r, g, b, a")]
    BadChannelMask(String),
    #[error("empty channel mask")]
    EmptyChannelMask,
    #[error("background '{0}' is neither 'transparent' nor '#rrggbb'")]
    BadBackground(String),
    #[error("mesh {mesh}: {attribute} has {len} values for {vertices} vertices")]
    AttributeLength {
        mesh: String,
        attribute: String,
        len: usize,
        vertices: usize,
    },
    #[error("mesh {mesh}: index count {count} is not a multiple of 3")]
    IndexCount { mesh: String, count: usize },
    #[error("mesh {mesh}: index {index} out of range for {vertices} vertices")]
    IndexOutOfRange {
        mesh: String,
        index: u32,
        vertices: usize,
    },
    #[error("cannot decode {format:?} data: {source}")]
    Decode {
        format: TextureFormat,
        #[source]
        source: image_dds::error::SurfaceError,
    },
    #[error("texture data is {len} bytes, shorter than its {format:?} mip 0 needs")]
    ShortData { format: TextureFormat, len: usize },
}

#[cfg(test)]
mod tests {
    use super::SceneError;
    use crate::scene::debug::parse_channel_mask;
    use crate::scene::{Background, DebugMode, Mesh, Transition};
    use glam::{Vec2, Vec3};

    #[test]
    fn typed_names_and_values_give_typed_errors_that_say_what_is_accepted() {
        match DebugMode::parse("nope") {
            Err(SceneError::UnknownDebugMode { given, known }) => {
                assert_eq!(given, "nope");
                assert!(known.contains("albedo") && known.contains("colorset7_raw"));
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            Transition::from_name("silver"),
            Err(SceneError::UnknownTransition(s)) if s == "silver"
        ));
        assert!(matches!(
            parse_channel_mask("rx"),
            Err(SceneError::BadChannelMask(_))
        ));
        assert!(matches!(
            parse_channel_mask(""),
            Err(SceneError::EmptyChannelMask)
        ));
        // Lifted into the crate's error, the message is the subsystem's own.
        let e: crate::Error = Background::parse("#12").unwrap_err().into();
        assert!(matches!(
            e,
            crate::Error::Scene(SceneError::BadBackground(_))
        ));
        assert_eq!(
            e.to_string(),
            "background '#12' is neither 'transparent' nor '#rrggbb'"
        );
    }

    #[test]
    fn a_mesh_that_does_not_fit_its_vertices_names_the_mesh_and_the_value() {
        let mut m = Mesh::new("body");
        m.positions = vec![Vec3::ZERO; 3];
        m.indices = vec![0, 1, 2];
        assert!(m.check().is_ok());
        m.uvs[0] = Some(vec![Vec2::ZERO; 2]);
        let e = m.check().unwrap_err();
        assert!(
            matches!(
                &e,
                SceneError::AttributeLength {
                    len: 2,
                    vertices: 3,
                    ..
                }
            ),
            "{e:?}"
        );
        assert_eq!(e.to_string(), "mesh body: map1 has 2 values for 3 vertices");
        m.uvs[0] = None;
        m.indices = vec![0, 1, 3];
        assert_eq!(
            m.check().unwrap_err().to_string(),
            "mesh body: index 3 out of range for 3 vertices"
        );
        m.indices = vec![0, 1];
        assert!(matches!(
            m.check(),
            Err(SceneError::IndexCount { count: 2, .. })
        ));
    }
}
