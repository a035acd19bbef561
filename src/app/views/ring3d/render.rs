//! The wgpu side of the 3D ring view: pipelines, per-view buffers and
//! offscreen targets, and the egui paint callback.
//!
//! Each view renders its scene (ring, then the translucent liner with
//! depth writes off) into its own offscreen colour + depth target (4×
//! MSAA where the adapter has it) during `prepare`, and `paint` copies
//! that image into egui's render pass with one full-viewport triangle. So
//! the scene needs no depth buffer from egui, and the headless test renders
//! through exactly this code ([`Ring3dRenderer::prepare_view`]) and reads
//! the image back ([`Ring3dRenderer::view_texture`]).

use super::camera::OrbitCamera;
use super::mesh::{Mesh, VERTEX_BYTES};
use eframe::egui_wgpu::{self, wgpu};
use std::collections::HashMap;
use std::num::NonZeroU64;
use std::sync::Arc;

/// Format of the offscreen image: sRGB-encoded bytes, like egui's colours.
pub const SCENE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
const UNIFORM_BYTES: u64 = 112;

/// One frame of one view: what to draw and from where.
#[derive(Clone)]
pub struct SceneFrame {
    /// The ring solid.
    pub ring: Arc<Mesh>,
    /// The liner (drawn after the ring, translucent).
    pub liner: Arc<Mesh>,
    /// The camera.
    pub camera: OrbitCamera,
    /// Clear colour (sRGB bytes).
    pub background: [u8; 3],
}

impl SceneFrame {
    fn uniform_bytes(&self, aspect: f32) -> Vec<u8> {
        let c = &self.camera;
        let (r, up, back) = c.basis();
        let eye = c.eye();
        // light from above left of the eye, ambient 0.4
        let l: Vec<f32> = (0..3).map(|i| back[i] + 0.7 * up[i] - 0.4 * r[i]).collect();
        let mut f: Vec<f32> = c.view_proj(aspect).iter().flatten().copied().collect();
        f.extend_from_slice(&[eye[0], eye[1], eye[2], 1.0]);
        f.extend_from_slice(&[l[0], l[1], l[2], 0.4]);
        f.extend_from_slice(&[0.5, 3.0, 0.0, 0.0]);
        f.iter().flat_map(|v| v.to_le_bytes()).collect()
    }
}

struct GpuMesh {
    source: Arc<Mesh>,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    count: u32,
}

struct Targets {
    size: [u32; 2],
    msaa: Option<wgpu::TextureView>,
    resolved: wgpu::Texture,
    resolved_view: wgpu::TextureView,
    depth: wgpu::TextureView,
    blit: wgpu::BindGroup,
}

struct ViewGpu {
    uniforms: wgpu::Buffer,
    bind: wgpu::BindGroup,
    ring: Option<GpuMesh>,
    liner: Option<GpuMesh>,
    targets: Option<Targets>,
}

/// Everything the 3D views need on the GPU (kept in egui-wgpu's callback
/// resources).
pub struct Ring3dRenderer {
    ring_pipeline: wgpu::RenderPipeline,
    liner_pipeline: wgpu::RenderPipeline,
    blit_pipeline: wgpu::RenderPipeline,
    scene_layout: wgpu::BindGroupLayout,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    samples: u32,
    views: HashMap<u64, ViewGpu>,
}

fn vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    const ATTRS: [wgpu::VertexAttribute; 3] =
        wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Unorm8x4];
    wgpu::VertexBufferLayout {
        array_stride: VERTEX_BYTES as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &ATTRS,
    }
}

/// MSAA samples for the offscreen target: 4 where the adapter can, else
/// 1; 1 on a software rasteriser (llvmpipe, lavapipe, SwiftShader), where
/// 4× costs several times the frame time.
pub fn scene_samples(adapter: &wgpu::Adapter) -> u32 {
    if adapter.get_info().device_type == wgpu::DeviceType::Cpu {
        return 1;
    }
    let ok = |f| {
        adapter
            .get_texture_format_features(f)
            .flags
            .sample_count_supported(4)
    };
    if ok(SCENE_FORMAT) && ok(DEPTH_FORMAT) {
        4
    } else {
        1
    }
}

impl Ring3dRenderer {
    /// The pipelines for a device; `target_format` and `target_samples`
    /// are those of the egui pass the image is copied into (eframe's
    /// defaults: no MSAA, no depth), `samples` the offscreen MSAA count.
    pub fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        target_samples: u32,
        samples: u32,
    ) -> Self {
        let module = device.create_shader_module(wgpu::include_wgsl!("shader.wgsl"));
        let scene_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ring3d_scene"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: NonZeroU64::new(UNIFORM_BYTES),
                },
                count: None,
            }],
        });
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ring3d_blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let layout = |bgl: &wgpu::BindGroupLayout| {
            device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("ring3d"),
                bind_group_layouts: &[Some(bgl)],
                immediate_size: 0,
            })
        };
        let scene_pl = layout(&scene_layout);
        let scene_pipeline = |entry: &str, blend: Option<wgpu::BlendState>, write: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(entry),
                layout: Some(&scene_pl),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_scene"),
                    compilation_options: Default::default(),
                    buffers: &[Some(vertex_layout())],
                },
                primitive: wgpu::PrimitiveState {
                    cull_mode: None,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(write),
                    depth_compare: Some(wgpu::CompareFunction::LessEqual),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: SCENE_FORMAT,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let ring_pipeline = scene_pipeline("fs_ring", None, true);
        let liner_pipeline =
            scene_pipeline("fs_liner", Some(wgpu::BlendState::ALPHA_BLENDING), false);
        let blit_pl = layout(&blit_layout);
        let blit_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("ring3d_blit"),
            layout: Some(&blit_pl),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_blit"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: Default::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState {
                count: target_samples.max(1),
                ..Default::default()
            },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some(if target_format.is_srgb() {
                    "fs_blit_linear"
                } else {
                    "fs_blit_gamma"
                }),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("ring3d_blit"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Self {
            ring_pipeline,
            liner_pipeline,
            blit_pipeline,
            scene_layout,
            blit_layout,
            sampler,
            samples,
            views: HashMap::new(),
        }
    }

    /// Offscreen MSAA samples in use.
    pub fn samples(&self) -> u32 {
        self.samples
    }

    fn new_view(&self, device: &wgpu::Device) -> ViewGpu {
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ring3d_uniforms"),
            size: UNIFORM_BYTES,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ring3d_uniforms"),
            layout: &self.scene_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        ViewGpu {
            uniforms,
            bind,
            ring: None,
            liner: None,
            targets: None,
        }
    }

    fn targets(&self, device: &wgpu::Device, size: [u32; 2]) -> Targets {
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let tex = |label, format, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let view = |t: &wgpu::Texture| t.create_view(&Default::default());
        let resolved = tex(
            "ring3d_image",
            SCENE_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let resolved_view = view(&resolved);
        let msaa = (self.samples > 1).then(|| {
            view(&tex(
                "ring3d_msaa",
                SCENE_FORMAT,
                self.samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            ))
        });
        let depth = view(&tex(
            "ring3d_depth",
            DEPTH_FORMAT,
            self.samples,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        ));
        let blit = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ring3d_blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&resolved_view),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        Targets {
            size,
            msaa,
            resolved,
            resolved_view,
            depth,
            blit,
        }
    }

    /// Uploads one view's scene (meshes only when they changed) and renders
    /// it into the view's offscreen image of `size` pixels.
    pub fn prepare_view(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        key: u64,
        scene: &SceneFrame,
        size: [u32; 2],
    ) {
        let limit = device.limits().max_texture_dimension_2d.max(1);
        let size = [size[0].clamp(1, limit), size[1].clamp(1, limit)];
        if !self.views.contains_key(&key) {
            let v = self.new_view(device);
            self.views.insert(key, v);
        }
        let needs_targets = self
            .views
            .get(&key)
            .is_none_or(|v| v.targets.as_ref().is_none_or(|t| t.size != size));
        let targets = needs_targets.then(|| self.targets(device, size));
        let Some(view) = self.views.get_mut(&key) else {
            return;
        };
        if let Some(t) = targets {
            view.targets = Some(t);
        }
        upload(device, queue, &mut view.ring, &scene.ring);
        upload(device, queue, &mut view.liner, &scene.liner);
        let aspect = size[0] as f32 / size[1] as f32;
        queue.write_buffer(&view.uniforms, 0, &scene.uniform_bytes(aspect));
        let Some(t) = &view.targets else { return };
        let bg = scene.background.map(|c| c as f64 / 255.0);
        let (target, resolve) = match &t.msaa {
            Some(m) => (m, Some(&t.resolved_view)),
            None => (&t.resolved_view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("ring3d_scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color {
                        r: bg[0],
                        g: bg[1],
                        b: bg[2],
                        a: 1.0,
                    }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &t.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &view.bind, &[]);
        for (pipeline, mesh) in [
            (&self.ring_pipeline, &view.ring),
            (&self.liner_pipeline, &view.liner),
        ] {
            if let Some(m) = mesh.as_ref().filter(|m| m.count > 0) {
                pass.set_pipeline(pipeline);
                pass.set_vertex_buffer(0, m.vertices.slice(..));
                pass.set_index_buffer(m.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..m.count, 0, 0..1);
            }
        }
    }

    /// Copies a view's image into egui's pass (viewport set by egui).
    pub fn paint_view(&self, key: u64, pass: &mut wgpu::RenderPass<'static>) {
        let Some(t) = self.views.get(&key).and_then(|v| v.targets.as_ref()) else {
            return;
        };
        pass.set_pipeline(&self.blit_pipeline);
        pass.set_bind_group(0, &t.blit, &[]);
        pass.draw(0..3, 0..1);
    }

    /// A view's last image (Rgba8Unorm, for tests and captures).
    pub fn view_texture(&self, key: u64) -> Option<&wgpu::Texture> {
        self.views
            .get(&key)
            .and_then(|v| v.targets.as_ref())
            .map(|t| &t.resolved)
    }
}

fn upload(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    slot: &mut Option<GpuMesh>,
    mesh: &Arc<Mesh>,
) {
    if slot.as_ref().is_some_and(|g| Arc::ptr_eq(&g.source, mesh)) {
        return;
    }
    let vb = mesh.vertex_bytes();
    let ib = mesh.index_bytes();
    let fits = |b: &wgpu::Buffer, n: usize| b.size() >= n as u64;
    let reuse = slot
        .as_ref()
        .is_some_and(|g| fits(&g.vertices, vb.len()) && fits(&g.indices, ib.len()));
    if !reuse {
        let buf = |label, n: usize, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: (n.max(4) as u64).next_multiple_of(4),
                usage: usage | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        *slot = Some(GpuMesh {
            source: mesh.clone(),
            vertices: buf("ring3d_vertices", vb.len(), wgpu::BufferUsages::VERTEX),
            indices: buf("ring3d_indices", ib.len(), wgpu::BufferUsages::INDEX),
            count: 0,
        });
    }
    if let Some(g) = slot {
        if !vb.is_empty() {
            queue.write_buffer(&g.vertices, 0, &vb);
        }
        if !ib.is_empty() {
            queue.write_buffer(&g.indices, 0, &ib);
        }
        g.source = mesh.clone();
        g.count = mesh.indices.len() as u32;
    }
}

/// The egui paint callback of one view.
pub struct Ring3dCallback {
    /// The view's key.
    pub key: u64,
    /// What to draw.
    pub scene: SceneFrame,
    /// Size of the view in physical pixels.
    pub size_px: [u32; 2],
}

impl egui_wgpu::CallbackTrait for Ring3dCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get_mut::<Ring3dRenderer>() {
            r.prepare_view(device, queue, encoder, self.key, &self.scene, self.size_px);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<Ring3dRenderer>() {
            r.paint_view(self.key, pass);
        }
    }
}

/// Puts the renderer into a render state's callback resources (at app
/// creation, natively and on the web); false where there is no state.
pub fn install(render_state: Option<&egui_wgpu::RenderState>) -> bool {
    let Some(rs) = render_state else {
        return false;
    };
    let samples = scene_samples(&rs.adapter);
    let r = Ring3dRenderer::new(&rs.device, rs.target_format, 1, samples);
    rs.renderer.write().callback_resources.insert(r);
    true
}
