//! A content hash of a [`Frame`]: goldens are keyed by it.

use sha2::{Digest, Sha256};

use crate::frame::Frame;

/// Bumped whenever the byte layout below changes, so old and new hashes never collide.
const HASH_LAYOUT: &[u8] = b"shadecheck-frame-v1\0";

impl Frame {
    /// Hex SHA-256 (64 lower-case digits) of every number of the frame, as little-endian IEEE/u32 bits,
    /// in this fixed order: a layout tag; width, height; the vertex count, then positions (x, y, z each),
    /// normals; the index count, then indices; `model_view` and `projection` (column-major, 16 each),
    /// `normal_matrix` (column-major, 9); ambient (3), count, and for each of the 4 light slots position
    /// (4), diffuse, specular, attenuation (3 each); material ambient, diffuse, specular (3 each),
    /// shininess.
    ///
    /// So it changes whenever anything that can change a rendered pixel changes (the decoys in unused
    /// slots included), and distinguishes −0.0 from +0.0.
    pub fn content_hash(&self) -> String {
        let mut h = Sha256::new();
        h.update(HASH_LAYOUT);
        let u32s = |h: &mut Sha256, xs: &[u32]| xs.iter().for_each(|x| h.update(x.to_le_bytes()));
        let f32s = |h: &mut Sha256, xs: &[f32]| xs.iter().for_each(|x| h.update(x.to_bits().to_le_bytes()));
        u32s(&mut h, &[self.width, self.height, self.mesh.positions.len() as u32]);
        f32s(&mut h, self.mesh.positions.as_flattened());
        u32s(&mut h, &[self.mesh.normals.len() as u32]);
        f32s(&mut h, self.mesh.normals.as_flattened());
        u32s(&mut h, &[self.mesh.indices.len() as u32]);
        u32s(&mut h, &self.mesh.indices);
        let t = &self.uniforms.transforms;
        f32s(&mut h, t.model_view.as_flattened());
        f32s(&mut h, t.projection.as_flattened());
        f32s(&mut h, t.normal_matrix.as_flattened());
        let l = &self.uniforms.lighting;
        f32s(&mut h, &l.ambient);
        u32s(&mut h, &[l.count]);
        for light in &l.lights {
            f32s(&mut h, &light.position);
            f32s(&mut h, &light.diffuse);
            f32s(&mut h, &light.specular);
            f32s(&mut h, &light.attenuation);
        }
        let m = &self.uniforms.material;
        f32s(&mut h, &m.ambient);
        f32s(&mut h, &m.diffuse);
        f32s(&mut h, &m.specular);
        f32s(&mut h, &[m.shininess]);
        h.finalize().iter().map(|b| format!("{b:02x}")).collect()
    }
}
