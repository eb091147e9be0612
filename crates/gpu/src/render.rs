//! One device per adapter, a pipeline cache, and the draw + readback of a frame.

use std::collections::hash_map::DefaultHasher;
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::num::NonZeroU64;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{mpsc, Arc, Mutex, OnceLock};
use std::time::Duration;

use framebuffer::Image;
use scene::{Frame, Specialisation};
use wgpu::util::DeviceExt;

use crate::adapter::runtime;
use crate::{f16_to_f32, AdapterDescription, GpuError};

/// How long one draw and its readback may take before it counts as hung. A 1024×1024 catalog frame
/// takes well under a second even on llvmpipe; a minute only trips on a loop that never ends.
const DRAW_TIMEOUT: Duration = Duration::from_secs(60);

/// The depth attachment's format: the most precise one every adapter renders to.
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The contract's entry points.
const VERTEX_ENTRY: &str = "vs_main";
const FRAGMENT_ENTRY: &str = "fs_main";

/// The colour target's format: the most precise float format the adapter can render to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TargetFormat {
    /// 32-bit float channels: the shader's f32 output is stored exactly (Vulkan, Metal, DX12).
    Rgba32Float,
    /// 16-bit float channels, where the adapter cannot render to Rgba32Float (GL on llvmpipe).
    Rgba16Float,
}

impl TargetFormat {
    /// The wgpu format.
    fn wgpu(self) -> wgpu::TextureFormat {
        match self {
            TargetFormat::Rgba32Float => wgpu::TextureFormat::Rgba32Float,
            TargetFormat::Rgba16Float => wgpu::TextureFormat::Rgba16Float,
        }
    }

    /// Bytes per pixel in the target (and in the readback buffer).
    fn bytes_per_pixel(self) -> u32 {
        match self {
            TargetFormat::Rgba32Float => 16,
            TargetFormat::Rgba16Float => 8,
        }
    }

    /// The largest relative error storing an f32 in this format may add: half an ulp for the
    /// round-to-nearest conversion, doubled because the spec also allows round-toward-zero.
    /// f32: 2^-23 (no conversion at all in practice); f16: 10 mantissa bits, 2^-10.
    pub fn relative_precision(self) -> f32 {
        match self {
            TargetFormat::Rgba32Float => f32::EPSILON,
            TargetFormat::Rgba16Float => 1.0 / 1024.0,
        }
    }

    /// `rgba32float` / `rgba16float`, as WebGPU names them.
    pub fn name(self) -> &'static str {
        match self {
            TargetFormat::Rgba32Float => "rgba32float",
            TargetFormat::Rgba16Float => "rgba16float",
        }
    }
}

impl std::fmt::Display for TargetFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A frame rendered on a GPU.
#[derive(Clone, Debug)]
pub struct GpuRender {
    /// Linear RGBA in f32, row 0 at the top; (0, 0, 0, 0) where no fragment was written.
    pub image: Image,
    /// The colour target's format: bounds the precision of `image`.
    pub format: TargetFormat,
    /// Which adapter drew it.
    pub adapter: AdapterDescription,
}

/// What identifies a pipeline: the shader source (by hash, checked against the stored source), the
/// constants it was specialised with (as bits, so the key is `Eq`), and the colour target format.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct PipelineKey {
    source_hash: u64,
    constants: Vec<(String, u64)>,
    format: TargetFormat,
}

struct CachedPipeline {
    source: String,
    pipeline: wgpu::RenderPipeline,
}

/// An open device on one adapter, with its pipeline cache. [`Gpu::open`] hands out one shared device
/// per adapter per process, so a catalog run costs little more than its draws — and so two users of the
/// same adapter never hold separate devices (on the GL backend those share one EGL context and
/// clobber each other's state; seen as garbage renders when two tests ran at once).
pub struct Gpu {
    adapter: AdapterDescription,
    /// Serializes draws: error scopes and the readback are per draw, and GL wants one user at a time.
    draw: Mutex<()>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    format: TargetFormat,
    max_dimension: u32,
    bind_group_layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    pipelines: Mutex<HashMap<PipelineKey, Arc<CachedPipeline>>>,
    pipelines_created: AtomicUsize,
    /// Errors no error scope caught (they would panic in wgpu's default handler).
    uncaptured: Arc<Mutex<Vec<String>>>,
    /// Set when the device is lost.
    lost: Arc<Mutex<Option<String>>>,
}

/// Runs `f` inside validation, out-of-memory and internal error scopes; returns its value and every
/// error wgpu reported meanwhile. Scopes are per thread, so `f` must not hand work to another thread.
fn scoped<T>(device: &wgpu::Device, f: impl FnOnce() -> T) -> (T, Vec<String>) {
    let memory = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let internal = device.push_error_scope(wgpu::ErrorFilter::Internal);
    let validation = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let value = f();
    // Pop in the reverse order of the pushes.
    let futures = [validation.pop(), internal.pop(), memory.pop()];
    let errors = futures.into_iter().filter_map(pollster::block_on).map(|e| e.to_string()).collect();
    (value, errors)
}

impl Gpu {
    /// The process's device on `adapter` (one of [`crate::adapters`]), opened on first use with the
    /// adapter's own limits and shared afterwards.
    pub fn open(adapter: &AdapterDescription) -> Result<Arc<Gpu>, GpuError> {
        static DEVICES: OnceLock<Mutex<HashMap<usize, Arc<Gpu>>>> = OnceLock::new();
        let mut devices = DEVICES.get_or_init(Default::default).lock().unwrap_or_else(|p| p.into_inner());
        if let Some(gpu) = devices.get(&adapter.index).filter(|g| g.adapter == *adapter && g.check_alive().is_ok()) {
            return Ok(Arc::clone(gpu));
        }
        let gpu = Arc::new(Gpu::create(adapter)?);
        devices.insert(adapter.index, Arc::clone(&gpu));
        Ok(gpu)
    }

    fn create(adapter: &AdapterDescription) -> Result<Gpu, GpuError> {
        let (wgpu_adapter, description) = runtime()
            .adapters
            .get(adapter.index)
            .filter(|(_, d)| d == adapter)
            .ok_or_else(|| GpuError::NoSuchAdapter { index: adapter.index, name: adapter.name.clone() })?;
        let limits = wgpu_adapter.limits();
        let descriptor = wgpu::DeviceDescriptor {
            label: Some("shadecheck"),
            required_features: wgpu::Features::empty(),
            required_limits: limits.clone(),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        };
        let (device, queue) = pollster::block_on(wgpu_adapter.request_device(&descriptor))
            .map_err(|e| GpuError::Device { adapter: description.to_string(), message: e.to_string() })?;

        let uncaptured = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            sink.lock().unwrap_or_else(|p| p.into_inner()).push(e.to_string());
        }));
        let lost = Arc::new(Mutex::new(None));
        let flag = Arc::clone(&lost);
        device.set_device_lost_callback(move |reason, message| {
            *flag.lock().unwrap_or_else(|p| p.into_inner()) = Some(format!("{reason:?}: {message}"));
        });

        // Rgba32Float where the adapter can render to it (its format features say so), else Rgba16Float,
        // which WebGPU guarantees renderable.
        let f32_features = wgpu_adapter.get_texture_format_features(wgpu::TextureFormat::Rgba32Float);
        let format = if f32_features.allowed_usages.contains(wgpu::TextureUsages::RENDER_ATTACHMENT) {
            TargetFormat::Rgba32Float
        } else {
            TargetFormat::Rgba16Float
        };

        let entry = |binding: u32, size: usize| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: NonZeroU64::new(size as u64),
            },
            count: None,
        };
        let bind_group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("contract: transforms, lighting, material"),
            entries: &[
                entry(0, shaders::TRANSFORMS_SIZE),
                entry(1, shaders::LIGHTING_SIZE),
                entry(2, shaders::MATERIAL_SIZE),
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("contract"),
            bind_group_layouts: &[Some(&bind_group_layout)],
            immediate_size: 0,
        });

        Ok(Gpu {
            adapter: description.clone(),
            draw: Mutex::new(()),
            device,
            queue,
            format,
            max_dimension: limits.max_texture_dimension_2d,
            bind_group_layout,
            pipeline_layout,
            pipelines: Mutex::new(HashMap::new()),
            pipelines_created: AtomicUsize::new(0),
            uncaptured,
            lost,
        })
    }

    /// The adapter this device belongs to.
    pub fn adapter(&self) -> &AdapterDescription {
        &self.adapter
    }

    /// The colour target format every render of this device uses.
    pub fn format(&self) -> TargetFormat {
        self.format
    }

    /// How many render pipelines this device has created (cache misses), for tests and benchmarks.
    pub fn pipelines_created(&self) -> usize {
        self.pipelines_created.load(Ordering::Relaxed)
    }

    fn check_alive(&self) -> Result<(), GpuError> {
        match self.lost.lock().unwrap_or_else(|p| p.into_inner()).clone() {
            Some(message) => Err(GpuError::DeviceLost { adapter: self.adapter.to_string(), message }),
            None => Ok(()),
        }
    }

    fn take_uncaptured(&self) -> Vec<String> {
        std::mem::take(&mut *self.uncaptured.lock().unwrap_or_else(|p| p.into_inner()))
    }

    /// The pipeline for this shader and specialisation, from the cache or newly built.
    fn pipeline(
        &self,
        source: &str,
        path: &str,
        specialisation: Option<&Specialisation>,
    ) -> Result<Arc<CachedPipeline>, GpuError> {
        let mut hasher = DefaultHasher::new();
        source.hash(&mut hasher);
        let source_hash = hasher.finish();
        // The constants depend on which overrides the module declares, so look them up by the
        // specialisation first; a hit proves the source validated before.
        let spec_key: Vec<(String, u64)> = match specialisation {
            None => Vec::new(),
            Some(s) => shaders::override_constants(s).into_iter().map(|(k, v)| (k, v.to_bits())).collect(),
        };
        let key = PipelineKey { source_hash, constants: spec_key, format: self.format };
        if let Some(hit) = self.pipelines.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
            if hit.source == source {
                return Ok(Arc::clone(hit));
            }
        }

        let validated = shaders::validate(source, path)?;
        let constants = validated.pipeline_constants(specialisation);
        let constants: Vec<(&str, f64)> = constants.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let options =
            wgpu::PipelineCompilationOptions { constants: &constants, zero_initialize_workgroup_memory: false };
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
                source: wgpu::ShaderSource::Wgsl(source.into()),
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
                depth_stencil: Some(wgpu::DepthStencilState {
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
                        format: self.format.wgpu(),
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
        let cached = Arc::new(CachedPipeline { source: source.to_string(), pipeline });
        self.pipelines.lock().unwrap_or_else(|p| p.into_inner()).insert(key, Arc::clone(&cached));
        Ok(cached)
    }

    /// The reasons `frame` cannot be drawn, if any.
    fn check_frame(&self, frame: &Frame) -> Result<(), GpuError> {
        let (w, h, max) = (frame.width, frame.height, self.max_dimension);
        if w == 0 || h == 0 || w > max || h > max {
            return Err(GpuError::Frame(format!("{w}x{h} pixels; this adapter renders 1 to {max} pixels a side")));
        }
        let mesh = &frame.mesh;
        if mesh.positions.len() != mesh.normals.len() {
            let (p, n) = (mesh.positions.len(), mesh.normals.len());
            return Err(GpuError::Frame(format!(
                "{p} positions but {n} normals; there must be one normal per position"
            )));
        }
        if mesh.indices.len() % 3 != 0 {
            return Err(GpuError::Frame(format!("{} indices is not a whole number of triangles", mesh.indices.len())));
        }
        if let Some(bad) = mesh.indices.iter().find(|&&i| i as usize >= mesh.positions.len()) {
            return Err(GpuError::Frame(format!("index {bad} is out of range for {} vertices", mesh.positions.len())));
        }
        Ok(())
    }

    /// Renders `frame` with the WGSL `shader_source` (attributed to `shader_path` in messages), and
    /// reads the colour target back. `specialisation`: the pipeline constants to set, for shaders that
    /// declare the reference shaders' `override`s (usually `Some(frame.specialisation())`); `None`
    /// leaves every override at its default.
    pub fn render(
        &self,
        frame: &Frame,
        shader_source: &str,
        shader_path: &str,
        specialisation: Option<Specialisation>,
    ) -> Result<GpuRender, GpuError> {
        let _one_draw_at_a_time = self.draw.lock().unwrap_or_else(|p| p.into_inner());
        self.check_alive()?;
        self.check_frame(frame)?;
        let pipeline = self.pipeline(shader_source, shader_path, specialisation.as_ref())?;
        let draw_error = |message: String| GpuError::Draw {
            adapter: self.adapter.to_string(),
            path: shader_path.to_string(),
            message,
        };

        let (result, errors) = scoped(&self.device, || self.draw(frame, &pipeline.pipeline));
        let mut errors = errors;
        errors.extend(self.take_uncaptured());
        self.check_alive()?;
        let (readback, padded_row, index) = result;
        if !errors.is_empty() {
            return Err(draw_error(errors.join("\n")));
        }

        let slice = readback.slice(..);
        let (sender, receiver) = mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = sender.send(r);
        });
        let poll =
            self.device.poll(wgpu::PollType::Wait { submission_index: Some(index), timeout: Some(DRAW_TIMEOUT) });
        if let Err(e) = poll {
            return Err(match e {
                wgpu::PollError::Timeout => GpuError::Timeout {
                    adapter: self.adapter.to_string(),
                    path: shader_path.to_string(),
                    seconds: DRAW_TIMEOUT.as_secs(),
                },
                other => draw_error(other.to_string()),
            });
        }
        match receiver.recv_timeout(DRAW_TIMEOUT) {
            Ok(Ok(())) => {}
            Ok(Err(e)) => return Err(draw_error(format!("reading the image back failed: {e}"))),
            Err(_) => return Err(draw_error("reading the image back never completed".into())),
        }
        let image = {
            let view =
                slice.get_mapped_range().map_err(|e| draw_error(format!("reading the image back failed: {e}")))?;
            self.decode(frame.width, frame.height, padded_row, &view)
        };
        readback.unmap();
        Ok(GpuRender { image, format: self.format, adapter: self.adapter.clone() })
    }

    /// Records and submits the draw and the copy into a readback buffer; returns the buffer, its row
    /// pitch and the submission.
    fn draw(&self, frame: &Frame, pipeline: &wgpu::RenderPipeline) -> (wgpu::Buffer, u32, wgpu::SubmissionIndex) {
        let device = &self.device;
        let (width, height) = (frame.width, frame.height);
        let init = |label: &str, contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
        };
        let mesh = &frame.mesh;
        let positions = init("positions", bytemuck::cast_slice(&mesh.positions), wgpu::BufferUsages::VERTEX);
        let normals = init("normals", bytemuck::cast_slice(&mesh.normals), wgpu::BufferUsages::VERTEX);
        let indices = init("indices", bytemuck::cast_slice(&mesh.indices), wgpu::BufferUsages::INDEX);
        let bytes = shaders::pack(&frame.uniforms);
        let uniform = wgpu::BufferUsages::UNIFORM;
        let blocks = [
            init("transforms", &bytes.transforms, uniform),
            init("lighting", &bytes.lighting, uniform),
            init("material", &bytes.material, uniform),
        ];
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("uniforms"),
            layout: &self.bind_group_layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: blocks[0].as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: blocks[1].as_entire_binding() },
                wgpu::BindGroupEntry { binding: 2, resource: blocks[2].as_entire_binding() },
            ],
        });

        let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
        let texture = |label: &str, format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let colour = texture(
            "colour",
            self.format.wgpu(),
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = texture("depth", DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT);
        let colour_view = colour.create_view(&wgpu::TextureViewDescriptor::default());
        let depth_view = depth.create_view(&wgpu::TextureViewDescriptor::default());

        // Rows of the readback buffer are padded to wgpu's copy alignment (256 bytes).
        let row = width * self.format.bytes_per_pixel();
        let padded_row = row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });

        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("frame"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &colour_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth_view,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            if !mesh.indices.is_empty() {
                pass.set_pipeline(pipeline);
                pass.set_bind_group(0, &bind_group, &[]);
                pass.set_vertex_buffer(0, positions.slice(..));
                pass.set_vertex_buffer(1, normals.slice(..));
                pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.indices.len() as u32, 0, 0..1);
            }
        }
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &colour,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row),
                    rows_per_image: Some(height),
                },
            },
            size,
        );
        let index = self.queue.submit([encoder.finish()]);
        (readback, padded_row, index)
    }

    /// The readback buffer's rows as f32 pixels.
    fn decode(&self, width: u32, height: u32, padded_row: u32, bytes: &[u8]) -> Image {
        let mut image = Image::new(width, height, [0.0; 4]);
        let row_bytes = (width * self.format.bytes_per_pixel()) as usize;
        let pixels = bytes.chunks_exact(padded_row as usize).flat_map(|row| {
            let row = &row[..row_bytes];
            let channels: Vec<f32> = match self.format {
                TargetFormat::Rgba32Float => {
                    row.chunks_exact(4).map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]])).collect()
                }
                TargetFormat::Rgba16Float => {
                    row.chunks_exact(2).map(|b| f16_to_f32(u16::from_ne_bytes([b[0], b[1]]))).collect()
                }
            };
            channels.chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]).collect::<Vec<_>>()
        });
        for (dst, src) in image.pixels.iter_mut().zip(pixels) {
            *dst = src;
        }
        image
    }
}

/// A `Gpu` may be shared between threads (error scopes are per thread, so each render stays whole).
const _: () = {
    const fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Gpu>();
};
