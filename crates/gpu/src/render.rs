//! One device per adapter, and the render of a frame: pipeline (from the cache or built), draw under
//! a time limit, readback.

use std::collections::HashMap;
use std::num::NonZeroU64;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{mpsc, Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

use framebuffer::Image;
use scene::{Frame, Specialisation};

use crate::adapter::runtime;
use crate::pipeline::{CachedPipeline, PipelineKey};
use crate::watchdog::{whole_seconds, Runaway};
use crate::{f16_to_f32, AdapterDescription, GpuError, TargetFormat};

/// How long one draw and its readback may take by default before it counts as hung
/// ([`Gpu::set_draw_timeout`] changes it). A 1024×1024 catalog frame takes well under a second even on
/// llvmpipe; a minute only trips on a loop that never ends.
pub const DRAW_TIMEOUT: Duration = Duration::from_secs(60);

/// The depth attachment's format: the most precise one every adapter renders to.
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The contract's entry points.
pub(crate) const VERTEX_ENTRY: &str = "vs_main";
pub(crate) const FRAGMENT_ENTRY: &str = "fs_main";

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

/// An open device on one adapter, with its pipeline cache. [`Gpu::open`] hands out one shared device
/// per adapter per process, so a catalog run costs little more than its draws — and so two users of the
/// same adapter never hold separate devices (on the GL backend those share one EGL context and
/// clobber each other's state; seen as garbage renders when two tests ran at once).
pub struct Gpu {
    pub(crate) adapter: AdapterDescription,
    /// Serializes draws: error scopes and the readback are per draw, and GL wants one user at a time.
    draw: Mutex<()>,
    pub(crate) device: wgpu::Device,
    pub(crate) queue: wgpu::Queue,
    pub(crate) format: TargetFormat,
    max_dimension: u32,
    pub(crate) bind_group_layout: wgpu::BindGroupLayout,
    pub(crate) pipeline_layout: wgpu::PipelineLayout,
    pub(crate) pipelines: Mutex<HashMap<PipelineKey, Arc<CachedPipeline>>>,
    pub(crate) pipelines_created: AtomicUsize,
    /// Errors no error scope caught (they would panic in wgpu's default handler).
    uncaptured: Arc<Mutex<Vec<String>>>,
    /// Set when the device is lost.
    lost: Arc<Mutex<Option<String>>>,
    /// The time limit of one draw and its readback, in milliseconds.
    draw_timeout_ms: AtomicU64,
    /// A draw that exceeded its time limit and still occupies the device.
    pub(crate) runaway: Arc<Mutex<Option<Runaway>>>,
}

/// Runs `f` inside validation, out-of-memory and internal error scopes; returns its value and every
/// error wgpu reported meanwhile. Scopes are per thread, so `f` must not hand work to another thread.
pub(crate) fn scoped<T>(device: &wgpu::Device, f: impl FnOnce() -> T) -> (T, Vec<String>) {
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
            draw_timeout_ms: AtomicU64::new(DRAW_TIMEOUT.as_millis() as u64),
            runaway: Arc::new(Mutex::new(None)),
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

    /// The time limit of one draw and its readback ([`DRAW_TIMEOUT`] unless set).
    pub fn draw_timeout(&self) -> Duration {
        Duration::from_millis(self.draw_timeout_ms.load(Ordering::Relaxed))
    }

    /// Sets the time limit of every later draw and readback on this device — for every user of it,
    /// since [`Gpu::open`] shares one device per adapter. A draw over the limit is
    /// [`GpuError::Timeout`], and the device refuses to draw ([`GpuError::Busy`]) until that draw
    /// has ended. Clamped to at least a millisecond.
    pub fn set_draw_timeout(&self, timeout: Duration) {
        let ms = u64::try_from(timeout.as_millis()).unwrap_or(u64::MAX).max(1);
        self.draw_timeout_ms.store(ms, Ordering::Relaxed);
    }

    /// Whether this device can draw now: `Err` if it was lost ([`GpuError::DeviceLost`]) or a draw
    /// that exceeded its time limit still occupies it ([`GpuError::Busy`]).
    pub fn check_usable(&self) -> Result<(), GpuError> {
        self.check_alive()?;
        self.check_not_busy()
    }

    pub(crate) fn check_alive(&self) -> Result<(), GpuError> {
        match self.lost.lock().unwrap_or_else(|p| p.into_inner()).clone() {
            Some(message) => Err(GpuError::DeviceLost { adapter: self.adapter.to_string(), message }),
            None => Ok(()),
        }
    }

    pub(crate) fn take_uncaptured(&self) -> Vec<String> {
        std::mem::take(&mut *self.uncaptured.lock().unwrap_or_else(|p| p.into_inner()))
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
    /// leaves every override at its default. The source is validated only when no pipeline for it is
    /// cached; then this is [`Gpu::render_validated`].
    pub fn render(
        &self,
        frame: &Frame,
        shader_source: &str,
        shader_path: &str,
        specialisation: Option<Specialisation>,
    ) -> Result<GpuRender, GpuError> {
        let _one_draw_at_a_time = self.draw.lock().unwrap_or_else(|p| p.into_inner());
        self.check_usable()?;
        self.check_frame(frame)?;
        // As `shaders::validate` keeps it, so both entry points share the cache.
        let source = shader_source.strip_prefix('\u{feff}').unwrap_or(shader_source);
        let key = self.pipeline_key(source, specialisation.as_ref());
        let pipeline = match self.cached_pipeline(&key, source) {
            Some(hit) => hit,
            None => {
                let validated = shaders::validate(shader_source, shader_path)?;
                self.build_pipeline(&validated, specialisation.as_ref(), key)?
            }
        };
        self.draw_and_read(frame, &pipeline, shader_path)
    }

    /// Renders `frame` with a module `shaders::validate` made (parsed once, however many
    /// specialisations and adapters render it), and reads the colour target back. On a cache miss the
    /// module is checked by [`shaders::lint`] (a loop that never ends or a huge private array is
    /// [`GpuError::Refused`]), then specialised and canonicalised
    /// ([`shaders::Validated::for_pipeline`]) and handed to wgpu as naga IR. Pipelines are cached by
    /// `validated.source`, which must be the source `validated.module` was made from.
    pub fn render_validated(
        &self,
        frame: &Frame,
        validated: &shaders::Validated,
        specialisation: Option<Specialisation>,
    ) -> Result<GpuRender, GpuError> {
        let _one_draw_at_a_time = self.draw.lock().unwrap_or_else(|p| p.into_inner());
        self.check_usable()?;
        self.check_frame(frame)?;
        let key = self.pipeline_key(&validated.source, specialisation.as_ref());
        let pipeline = match self.cached_pipeline(&key, &validated.source) {
            Some(hit) => hit,
            None => self.build_pipeline(validated, specialisation.as_ref(), key)?,
        };
        self.draw_and_read(frame, &pipeline, &validated.path)
    }

    /// Draws `frame` with `pipeline` within the draw time limit and reads the image back.
    fn draw_and_read(&self, frame: &Frame, pipeline: &CachedPipeline, path: &str) -> Result<GpuRender, GpuError> {
        let deadline = Instant::now() + self.draw_timeout();
        let draw_error =
            |message: String| GpuError::Draw { adapter: self.adapter.to_string(), path: path.to_string(), message };
        let (encoded, errors) = scoped(&self.device, || self.encode(frame, &pipeline.pipeline, pipeline.depth));
        let mut errors = errors;
        errors.extend(self.take_uncaptured());
        self.check_alive()?;
        if !errors.is_empty() {
            return Err(draw_error(errors.join("\n")));
        }
        let (readback, padded_row) = (encoded.readback.clone(), encoded.padded_row);
        self.submit_and_wait(encoded.commands, encoded.resources, encoded.readback, path, deadline)?;
        // Submission errors arrive on the waiting thread, outside any error scope.
        let errors = self.take_uncaptured();
        self.check_alive()?;
        if !errors.is_empty() {
            return Err(draw_error(errors.join("\n")));
        }

        let slice = readback.slice(..);
        let (sender, receiver) = mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = sender.send(r);
        });
        let left = deadline.saturating_duration_since(Instant::now());
        let poll = self.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: Some(left) });
        let timeout = || GpuError::Timeout {
            adapter: self.adapter.to_string(),
            path: path.to_string(),
            seconds: whole_seconds(self.draw_timeout()),
        };
        match poll {
            Ok(_) => {}
            Err(wgpu::PollError::Timeout) => return Err(timeout()),
            Err(other) => return Err(draw_error(other.to_string())),
        }
        match receiver.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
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

    /// The readback buffer's rows as f32 pixels.
    fn decode(&self, width: u32, height: u32, padded_row: u32, bytes: &[u8]) -> Image {
        let row_bytes = (width * self.format.bytes_per_pixel()) as usize;
        let mut pixels = Vec::with_capacity(width as usize * height as usize);
        for row in bytes.chunks_exact(padded_row as usize).take(height as usize) {
            let row = &row[..row_bytes];
            match self.format {
                TargetFormat::Rgba32Float => pixels.extend(row.chunks_exact(16).map(|p| {
                    std::array::from_fn(|c| f32::from_ne_bytes([p[4 * c], p[4 * c + 1], p[4 * c + 2], p[4 * c + 3]]))
                })),
                TargetFormat::Rgba16Float => pixels.extend(
                    row.chunks_exact(8)
                        .map(|p| std::array::from_fn(|c| f16_to_f32(u16::from_ne_bytes([p[2 * c], p[2 * c + 1]])))),
                ),
            }
        }
        // A short buffer (never, for a buffer this crate sized) leaves the rest zero, as before.
        pixels.resize(width as usize * height as usize, [0.0; 4]);
        Image { width, height, pixels }
    }
}

/// A `Gpu` may be shared between threads (error scopes are per thread, so each render stays whole).
const _: () = {
    const fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Gpu>();
};
