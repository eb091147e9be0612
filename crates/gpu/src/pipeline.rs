//! The pipeline cache: one render pipeline per (shader source, specialisation, target format), built
//! from the module the `shaders` crate validated, so WGSL is parsed once per source, not per pipeline.

use std::borrow::Cow;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::sync::atomic::Ordering;
use std::sync::Arc;

use scene::Specialisation;

use crate::render::{scoped, Gpu, DEPTH_FORMAT, FRAGMENT_ENTRY, VERTEX_ENTRY};
use crate::{GpuError, TargetFormat};

/// What identifies a pipeline: the shader source (by hash, checked against the stored source), the
/// constants it was specialised with (as bits, so the key is `Eq`), and the colour target format.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct PipelineKey {
    source_hash: u64,
    constants: Vec<(String, u64)>,
    /// Whether the pipeline has a depth test (see [`depth_test`]).
    depth: bool,
    format: TargetFormat,
}

/// Whether a pipeline under `specialisation` depth-tests: always, unless a specialisation says the
/// frame's front faces cannot overlap (`depth_test == false`, a convex mesh). `None` (a student's
/// shader: its vertex stage may put vertices anywhere) keeps the test.
pub(crate) fn depth_test(specialisation: Option<&Specialisation>) -> bool {
    specialisation.is_none_or(|s| s.depth_test)
}

pub(crate) struct CachedPipeline {
    source: String,
    pub pipeline: wgpu::RenderPipeline,
    /// Whether `pipeline` expects a depth attachment.
    pub depth: bool,
}

impl Gpu {
    /// The cache key of `source` (as `shaders::validate` keeps it: without a byte-order mark) under
    /// `specialisation`.
    pub(crate) fn pipeline_key(&self, source: &str, specialisation: Option<&Specialisation>) -> PipelineKey {
        let mut hasher = DefaultHasher::new();
        source.hash(&mut hasher);
        // The constants a module gets depend on which overrides it declares, so key by the
        // specialisation itself; a hit proves the source validated before.
        let constants = match specialisation {
            None => Vec::new(),
            Some(s) => shaders::override_constants(s).into_iter().map(|(k, v)| (k, v.to_bits())).collect(),
        };
        PipelineKey { source_hash: hasher.finish(), constants, depth: depth_test(specialisation), format: self.format }
    }

    /// The cached pipeline for `key`, if it was built from `source`.
    pub(crate) fn cached_pipeline(&self, key: &PipelineKey, source: &str) -> Option<Arc<CachedPipeline>> {
        let cache = self.pipelines.lock().unwrap_or_else(|p| p.into_inner());
        cache.get(key).filter(|hit| hit.source == source).map(Arc::clone)
    }

    /// Builds the pipeline of `validated` under `specialisation` and caches it under `key`. The module
    /// is first held to the static checks that protect the GPU ([`shaders::lint`]), then specialised
    /// and canonicalised ([`shaders::Validated::for_pipeline`]) and handed to wgpu as naga IR.
    pub(crate) fn build_pipeline(
        &self,
        validated: &shaders::Validated,
        specialisation: Option<&Specialisation>,
        key: PipelineKey,
    ) -> Result<Arc<CachedPipeline>, GpuError> {
        let path = validated.path.as_str();
        let problems = shaders::lint(validated);
        if !problems.is_empty() {
            return Err(GpuError::Refused { path: path.to_string(), problems });
        }
        // The contract's words, before wgpu's: a pipeline is built only for a module that follows it.
        let problems = shaders::check_interface(&shaders::interface(&validated.module));
        if !problems.is_empty() {
            return Err(GpuError::Contract { path: path.to_string(), problems });
        }
        let module = validated.for_pipeline(specialisation)?;
        // The constants are folded into `module` already.
        let options = wgpu::PipelineCompilationOptions { constants: &[], zero_initialize_workgroup_memory: false };
        let attribute = |location: u32| wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x3,
            offset: 0,
            shader_location: location,
        };
        let (positions, normals) = ([attribute(0)], [attribute(1)]);
        let buffer = |attributes| wgpu::VertexBufferLayout {
            array_stride: 12,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes,
        };
        let (pipeline, errors) = scoped(&self.device, || {
            let module = self.device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(path),
                source: wgpu::ShaderSource::Naga(Cow::Owned(module)),
            });
            self.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(path),
                layout: Some(&self.pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some(VERTEX_ENTRY),
                    compilation_options: options.clone(),
                    buffers: &[Some(buffer(&positions)), Some(buffer(&normals))],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    strip_index_format: None,
                    front_face: wgpu::FrontFace::Ccw,
                    cull_mode: Some(wgpu::Face::Back),
                    unclipped_depth: false,
                    polygon_mode: wgpu::PolygonMode::Fill,
                    conservative: false,
                },
                depth_stencil: depth_test(specialisation).then(|| wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState { count: 1, mask: !0, alpha_to_coverage_enabled: false },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(FRAGMENT_ENTRY),
                    compilation_options: options.clone(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: crate::wgpu_format(self.format),
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        });
        let mut errors = errors;
        errors.extend(self.take_uncaptured());
        self.check_alive()?;
        if !errors.is_empty() {
            return Err(GpuError::Pipeline {
                adapter: self.adapter.to_string(),
                path: path.to_string(),
                message: errors.join("\n"),
                problems: shaders::check_interface(&shaders::interface(&validated.module)),
            });
        }
        self.pipelines_created.fetch_add(1, Ordering::Relaxed);
        let cached =
            Arc::new(CachedPipeline { source: validated.source.clone(), pipeline, depth: depth_test(specialisation) });
        self.pipelines.lock().unwrap_or_else(|p| p.into_inner()).insert(key, Arc::clone(&cached));
        Ok(cached)
    }
}
