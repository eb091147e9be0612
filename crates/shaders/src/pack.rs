//! The byte images of the contract's three uniform blocks, in WGSL's uniform address-space layout.
//!
//! WGSL rules used here: `vec3<f32>` and `vec4<f32>` align to 16 bytes; a `mat3x3<f32>` is three columns,
//! each padded to 16 bytes; a struct's size is rounded up to its alignment, which is also the stride
//! of `array<Light, 4>`. The tests derive every offset from naga's layout of `shaders/contract.wgsl` and
//! check each field lands exactly there, so this file cannot drift from the WGSL.

use scene::{Lighting, Material, Transforms, Uniforms};

/// `Transforms`: two `mat4x4` (64 bytes each) and a `mat3x3` (3 columns × 16 bytes).
pub const TRANSFORMS_SIZE: usize = 176;
/// `Light`: a vec4 and three vec3, each at a 16-byte boundary; 60 bytes rounded up to the alignment 16.
const LIGHT_STRIDE: usize = 64;
/// `Lighting`: `ambient` (12 bytes) and `count` (4) share the first 16 bytes, then four `Light`s.
pub const LIGHTING_SIZE: usize = 16 + 4 * LIGHT_STRIDE;
/// `Material`: three vec3 at 0, 16, 32; `shininess` fills the last vec3's padding at 44.
pub const MATERIAL_SIZE: usize = 48;

/// A column of a matrix, or a vec3, occupies 16 bytes.
const COLUMN_STRIDE: usize = 16;

/// The contents of the three uniform buffers at `@group(0) @binding(0..=2)`.
#[derive(Clone, Debug, PartialEq)]
pub struct UniformBytes {
    /// `@binding(0)`, [`TRANSFORMS_SIZE`] bytes.
    pub transforms: Vec<u8>,
    /// `@binding(1)`, [`LIGHTING_SIZE`] bytes.
    pub lighting: Vec<u8>,
    /// `@binding(2)`, [`MATERIAL_SIZE`] bytes.
    pub material: Vec<u8>,
}

/// Packs all three blocks.
pub fn pack(uniforms: &Uniforms) -> UniformBytes {
    UniformBytes {
        transforms: pack_transforms(&uniforms.transforms),
        lighting: pack_lighting(&uniforms.lighting),
        material: pack_material(&uniforms.material),
    }
}

/// A zeroed block that fields are written into at their byte offsets (padding stays zero).
struct Block(Vec<u8>);

impl Block {
    fn new(size: usize) -> Self {
        Block(vec![0; size])
    }

    fn f32s(&mut self, offset: usize, values: &[f32]) -> &mut Self {
        for (i, v) in values.iter().enumerate() {
            self.0[offset + 4 * i..offset + 4 * i + 4].copy_from_slice(&v.to_le_bytes());
        }
        self
    }

    fn u32(&mut self, offset: usize, value: u32) -> &mut Self {
        self.0[offset..offset + 4].copy_from_slice(&value.to_le_bytes());
        self
    }

    /// A column-major matrix: column `c` at `offset + c * COLUMN_STRIDE`.
    fn columns<const R: usize>(&mut self, offset: usize, columns: &[[f32; R]]) -> &mut Self {
        for (c, column) in columns.iter().enumerate() {
            self.f32s(offset + c * COLUMN_STRIDE, column);
        }
        self
    }
}

/// `Transforms`: `model_view` at 0, `projection` at 64, `normal_matrix` at 128.
pub fn pack_transforms(t: &Transforms) -> Vec<u8> {
    let mut b = Block::new(TRANSFORMS_SIZE);
    b.columns(0, &t.model_view).columns(64, &t.projection).columns(128, &t.normal_matrix);
    b.0
}

/// `Lighting`: `ambient` at 0, `count` at 12, `lights[i]` at 16 + 64 i with `position` at +0,
/// `diffuse` at +16, `specular` at +32, `attenuation` at +48.
pub fn pack_lighting(l: &Lighting) -> Vec<u8> {
    let mut b = Block::new(LIGHTING_SIZE);
    b.f32s(0, &l.ambient).u32(12, l.count);
    for (i, light) in l.lights.iter().enumerate() {
        let base = 16 + i * LIGHT_STRIDE;
        b.f32s(base, &light.position)
            .f32s(base + 16, &light.diffuse)
            .f32s(base + 32, &light.specular)
            .f32s(base + 48, &light.attenuation);
    }
    b.0
}

/// `Material`: `ambient` at 0, `diffuse` at 16, `specular` at 32, `shininess` at 44.
pub fn pack_material(m: &Material) -> Vec<u8> {
    let mut b = Block::new(MATERIAL_SIZE);
    b.f32s(0, &m.ambient).f32s(16, &m.diffuse).f32s(32, &m.specular).f32s(44, &[m.shininess]);
    b.0
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use naga::proc::Layouter;
    use naga::{Handle, Type, TypeInner};
    use scene::Light;

    use super::*;

    /// A scalar leaf of a uniform block: its byte offset and whether it is a `u32` (else `f32`).
    #[derive(Debug)]
    struct Leaf {
        offset: usize,
        is_u32: bool,
    }

    /// Every scalar of type `ty` placed at `base`, keyed by a path such as `lights[2].diffuse[1]`.
    /// Offsets come from naga only: struct member offsets and array strides from the IR, matrix column
    /// strides and struct sizes from the [`Layouter`].
    fn leaves(
        module: &naga::Module,
        layouter: &Layouter,
        ty: Handle<Type>,
        base: usize,
        path: String,
        out: &mut BTreeMap<String, Leaf>,
    ) {
        match &module.types[ty].inner {
            TypeInner::Scalar(s) => {
                out.insert(path, Leaf { offset: base, is_u32: s.kind == naga::ScalarKind::Uint });
            }
            TypeInner::Vector { size, scalar } => {
                for i in 0..*size as usize {
                    let leaf = Leaf {
                        offset: base + i * scalar.width as usize,
                        is_u32: scalar.kind == naga::ScalarKind::Uint,
                    };
                    out.insert(format!("{path}[{i}]"), leaf);
                }
            }
            TypeInner::Matrix { columns, rows, scalar } => {
                let column_stride = layouter[ty].size as usize / *columns as usize;
                for c in 0..*columns as usize {
                    for r in 0..*rows as usize {
                        let leaf = Leaf { offset: base + c * column_stride + r * scalar.width as usize, is_u32: false };
                        out.insert(format!("{path}[{c}][{r}]"), leaf);
                    }
                }
            }
            TypeInner::Array { base: element, size: naga::ArraySize::Constant(n), stride } => {
                for i in 0..n.get() as usize {
                    leaves(module, layouter, *element, base + i * *stride as usize, format!("{path}[{i}]"), out);
                }
            }
            TypeInner::Struct { members, .. } => {
                for m in members {
                    let name = m.name.clone().unwrap();
                    let path = if path.is_empty() { name } else { format!("{path}.{name}") };
                    leaves(module, layouter, m.ty, base + m.offset as usize, path, out);
                }
            }
            other => panic!("unexpected type in a uniform block: {other:?}"),
        }
    }

    /// The layout naga computes for the struct type called `name` in the contract: (size, leaves).
    fn contract_layout(name: &str) -> (usize, BTreeMap<String, Leaf>) {
        let module = naga::front::wgsl::parse_str(crate::CONTRACT_WGSL).unwrap();
        let mut layouter = Layouter::default();
        layouter.update(module.to_ctx()).unwrap();
        let (ty, _) = module.types.iter().find(|(_, t)| t.name.as_deref() == Some(name)).unwrap();
        let mut out = BTreeMap::new();
        leaves(&module, &layouter, ty, 0, String::new(), &mut out);
        (layouter[ty].size as usize, out)
    }

    /// Distinct values for every field, and the value each field path (`lighting.lights[2].diffuse[1]`)
    /// must read back: a misplaced value names the field it belongs to.
    fn distinct_uniforms() -> (Uniforms, BTreeMap<String, f64>) {
        let mut expected = BTreeMap::new();
        let mut value = |path: String| {
            let v = expected.len() as f32 + 1.0;
            expected.insert(path, f64::from(v));
            v
        };
        fn vec<const N: usize>(value: &mut impl FnMut(String) -> f32, name: &str) -> [f32; N] {
            std::array::from_fn(|i| value(format!("{name}[{i}]")))
        }
        fn mat<const C: usize, const R: usize>(value: &mut impl FnMut(String) -> f32, name: &str) -> [[f32; R]; C] {
            std::array::from_fn(|c| vec(value, &format!("{name}[{c}]")))
        }
        let transforms = Transforms {
            model_view: mat(&mut value, "transforms.model_view"),
            projection: mat(&mut value, "transforms.projection"),
            normal_matrix: mat(&mut value, "transforms.normal_matrix"),
        };
        let ambient = vec(&mut value, "lighting.ambient");
        let lights: [Light; 4] = std::array::from_fn(|j| {
            let p = format!("lighting.lights[{j}]");
            Light {
                position: vec(&mut value, &format!("{p}.position")),
                diffuse: vec(&mut value, &format!("{p}.diffuse")),
                specular: vec(&mut value, &format!("{p}.specular")),
                attenuation: vec(&mut value, &format!("{p}.attenuation")),
            }
        });
        let material = Material {
            ambient: vec(&mut value, "material.ambient"),
            diffuse: vec(&mut value, "material.diffuse"),
            specular: vec(&mut value, "material.specular"),
            shininess: value("material.shininess".into()),
        };
        let count = 1000;
        expected.insert("lighting.count".into(), f64::from(count));
        let lighting = Lighting { ambient, count, lights };
        (Uniforms { transforms, lighting, material }, expected)
    }

    fn read(bytes: &[u8], leaf: &Leaf) -> f64 {
        let word: [u8; 4] = bytes[leaf.offset..leaf.offset + 4].try_into().unwrap();
        if leaf.is_u32 {
            f64::from(u32::from_le_bytes(word))
        } else {
            f64::from(f32::from_le_bytes(word))
        }
    }

    #[test]
    fn packing_puts_every_field_at_nagas_offset() {
        let (uniforms, expected) = distinct_uniforms();
        let bytes = pack(&uniforms);
        for (block, prefix, packed) in [
            ("Transforms", "transforms.", &bytes.transforms),
            ("Lighting", "lighting.", &bytes.lighting),
            ("Material", "material.", &bytes.material),
        ] {
            let (size, leaves) = contract_layout(block);
            assert_eq!(packed.len(), size, "{block}: packed {} bytes, naga's size is {size}", packed.len());
            let rust_fields: Vec<&str> = expected.keys().filter_map(|k| k.strip_prefix(prefix)).collect();
            let wgsl_fields: Vec<&str> = leaves.keys().map(String::as_str).collect();
            assert_eq!(rust_fields, wgsl_fields, "{block}: the Rust type and the WGSL struct have different fields");
            for (path, leaf) in &leaves {
                let want = expected[&format!("{prefix}{path}")];
                let got = read(packed, leaf);
                assert_eq!(got, want, "{block}.{path} at naga's offset {}: expected {want}, actual {got}", leaf.offset);
            }
        }
    }

    #[test]
    fn padding_is_zero() {
        let (uniforms, _) = distinct_uniforms();
        let bytes = pack(&uniforms);
        for (block, packed) in
            [("Transforms", &bytes.transforms), ("Lighting", &bytes.lighting), ("Material", &bytes.material)]
        {
            let (_, leaves) = contract_layout(block);
            let mut used = vec![false; packed.len()];
            for leaf in leaves.values() {
                used[leaf.offset..leaf.offset + 4].iter_mut().for_each(|u| *u = true);
            }
            for (i, (&byte, &used)) in packed.iter().zip(&used).enumerate() {
                assert!(used || byte == 0, "{block}: padding byte {i} is {byte}");
            }
        }
    }
}
