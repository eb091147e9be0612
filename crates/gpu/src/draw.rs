//! The commands of one frame: its buffers, targets and render pass, recorded but not submitted.

use scene::Frame;
use wgpu::util::DeviceExt;

use crate::render::{Gpu, DEPTH_FORMAT};

/// Everything the draw uses, kept alive until it has ended: dropped on the thread that waited for it,
/// so a caller that gave up on a runaway draw never waits for the driver to free them.
pub(crate) struct Resources {
    _buffers: Vec<wgpu::Buffer>,
    _textures: Vec<wgpu::Texture>,
    _views: Vec<wgpu::TextureView>,
    _bind_group: wgpu::BindGroup,
}

/// A recorded frame.
pub(crate) struct Encoded {
    /// The render pass and the copy of the colour target into `readback`.
    pub commands: wgpu::CommandBuffer,
    /// Where the image arrives, rows padded to `padded_row` bytes.
    pub readback: wgpu::Buffer,
    pub padded_row: u32,
    pub resources: Resources,
}

impl Gpu {
    /// Records the draw of `frame` with `pipeline` and the copy of the image into a readback buffer;
    /// `depth`: whether the pipeline has a depth test (else the pass has no depth attachment at all).
    pub(crate) fn encode(&self, frame: &Frame, pipeline: &wgpu::RenderPipeline, depth: bool) -> Encoded {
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
            crate::wgpu_format(self.format),
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = depth.then(|| texture("depth", DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT));
        let colour_view = colour.create_view(&wgpu::TextureViewDescriptor::default());
        let depth_view = depth.as_ref().map(|d| d.create_view(&wgpu::TextureViewDescriptor::default()));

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
                depth_stencil_attachment: depth_view.as_ref().map(|view| wgpu::RenderPassDepthStencilAttachment {
                    view,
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
        Encoded {
            commands: encoder.finish(),
            readback,
            padded_row,
            resources: Resources {
                _buffers: [positions, normals, indices].into_iter().chain(blocks).collect(),
                _textures: std::iter::once(colour).chain(depth).collect(),
                _views: std::iter::once(colour_view).chain(depth_view).collect(),
                _bind_group: bind_group,
            },
        }
    }
}
