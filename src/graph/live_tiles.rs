//! Drawing a zero-preserving filter pass only where it has work (a pass's
//! `live_tiles`): the bloom's levels are zero farther than their kernels
//! reach from the bright pass's colour, and on most pictures that is most
//! of each level. Pass `of`'s 16×16 tiles that hold colour are marked —
//! by its own `fs_main` as it draws, where `shader::mark_tiles` could give
//! it the store, else by the fragments of a triangle over its texture after
//! it — and summed into a table (`TileCensus`); a pass on
//! live tiles then first draws a quad into a depth mask over each of its
//! own tiles that can see a marked one (`TileMask`), and its full-screen
//! triangle's depth test skips the rest, which keep the clear: zero. The
//! texels drawn are drawn by the same triangle and shader as without the
//! mask, so the texture's colour is the same texel for texel; off the live
//! tiles it is transparent black, as a zero-preserving pass cleared for
//! zero input has it (its promise is its colour's) (`shaders/live_tiles.wgsl`).

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};

use crate::gpu::GpuContext;

use super::GraphError;
use super::shared::{read_word, storage_entry, texture_entry, word_buffer};
use super::target::Target;

/// The side of a tile, in texels (the WGSL's `TILE` too).
const TILE: u32 = crate::shader::TILE_SIDE;

/// The mask's depth format: 0 on a live tile, 1 elsewhere.
pub(super) const MASK_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth16Unorm;

/// How the pass's triangle meets the mask: it is drawn at depth 0, so it
/// passes where a tile's quad left 0 and fails where the clear left 1.
pub(super) fn mask_test() -> wgpu::DepthStencilState {
    wgpu::DepthStencilState {
        format: MASK_FORMAT,
        depth_write_enabled: Some(false),
        depth_compare: Some(wgpu::CompareFunction::GreaterEqual),
        stencil: Default::default(),
        bias: Default::default(),
    }
}

/// How many tiles cover `size` texels, across and down.
fn tiles_of((width, height): (u32, u32)) -> (u32, u32) {
    (width.div_ceil(TILE), height.div_ceil(TILE))
}

/// The pipelines every census and mask share.
pub(super) struct LiveTilesPipelines {
    census_layout: wgpu::BindGroupLayout,
    mask_layout: wgpu::BindGroupLayout,
    /// The table a pass that marks its own tiles stores into (`TILE_MARKS_GROUP`).
    pub marks_layout: wgpu::BindGroupLayout,
    mark: wgpu::RenderPipeline,
    rows: wgpu::ComputePipeline,
    columns: wgpu::ComputePipeline,
    count: wgpu::ComputePipeline,
    module: wgpu::ShaderModule,
    mask_pipeline_layout: wgpu::PipelineLayout,
}

/// Pass `of`'s marked tiles, summed: what its census writes each frame.
pub(super) struct TileCensus {
    group: wgpu::BindGroup,
    /// The table bound for a pass that marks its own tiles.
    pub marks_group: wgpu::BindGroup,
    table: wgpu::Buffer,
    /// What the marking triangle is drawn into: a depth texture of the
    /// pass's size, never written (the fragments only store marks).
    attachment: wgpu::TextureView,
    /// The table's last sum, the count of marked tiles, copied for the CPU:
    /// the pass's zero probe (`ZeroProbe`'s answer, which it replaces).
    readback: wgpu::Buffer,
    size: (u32, u32),
}

/// A pass's depth mask of its live tiles, and the count of them.
pub(super) struct TileMask {
    /// Its pass's size, the size of the pass it reads, and how far.
    geometry: TileGeometry,
    pipeline: wgpu::RenderPipeline,
    group: wgpu::BindGroup,
    pub depth: wgpu::TextureView,
    tiles: u32,
    live: wgpu::Buffer,
    readback: wgpu::Buffer,
    /// The live tiles the last count found (`u32::MAX` before one), which
    /// decides whether the next frame draws through the mask.
    last_live: AtomicU32,
    /// Whether the frame last recorded drew through the mask.
    masked: AtomicBool,
    /// Frames drawn whole since the mask was last drawn through.
    whole_frames: AtomicU32,
}

/// While a pass is drawn whole its tiles are counted every this many
/// frames only (to see when the mask pays again): on noise the counts were
/// most of what drawing on live tiles cost over drawing whole.
const WHOLE_FRAMES_PER_COUNT: u32 = 8;

/// Where a pass on live tiles reads the pass they are of: what `vs_tile`'s
/// `Mask` uniform holds.
#[derive(Clone, Copy, Debug)]
struct TileGeometry {
    size: (u32, u32),
    of_size: (u32, u32),
    reach: [f32; 2],
}

impl TileGeometry {
    /// Whether `tile` of the pass can see a marked tile in `table` (the
    /// census's summed-area table): `is_live` of `shaders/live_tiles.wgsl`,
    /// in the same f32 arithmetic.
    fn is_live(&self, table: &[u32], (x, y): (u32, u32)) -> bool {
        let of_tiles = tiles_of(self.of_size);
        let axis = |tile: u32, size: u32, of_size: u32, reach: f32, of_tiles: u32| {
            let scale = of_size as f32 / size as f32;
            let low = (tile * TILE) as f32 * scale - reach;
            let high = ((tile + 1) * TILE).min(size) as f32 * scale + reach;
            let first = (low / TILE as f32).floor().max(0.0) as u32;
            let end = (high / TILE as f32).ceil().min(of_tiles as f32) as u32;
            (first, end)
        };
        let (x0, x1) = axis(x, self.size.0, self.of_size.0, self.reach[0], of_tiles.0);
        let (y0, y1) = axis(y, self.size.1, self.of_size.1, self.reach[1], of_tiles.1);
        if x1 <= x0 || y1 <= y0 {
            return false;
        }
        let width = of_tiles.0 as usize + 1;
        let at = |x: u32, y: u32| table.get(y as usize * width + x as usize).copied().unwrap_or(0);
        at(x1, y1).wrapping_add(at(x0, y0)).wrapping_sub(at(x1, y0)).wrapping_sub(at(x0, y1)) > 0
    }
}

/// Which of a pass's tiles are live: those its mask draws, as the last
/// census of the pass they are of found them (the inspector's overlay).
#[derive(Clone, Debug, PartialEq)]
pub struct LiveTileMap {
    /// The pass's size in texels.
    pub size: (u32, u32),
    /// A tile's side in texels.
    pub tile: u32,
    /// Each tile, row-major: live.
    pub live: Vec<bool>,
    /// The last frame drew the pass whole (its tiles were mostly live).
    pub drawn_whole: bool,
}

impl LiveTileMap {
    /// The tiles across and down.
    pub fn tiles(&self) -> (u32, u32) {
        tiles_of(self.size)
    }
}

/// Above this share of live tiles a pass is drawn whole: the mask's quads
/// and every fragment's depth test then cost more than the few tiles they
/// leave out (on noise, every tile live, the masked levels took 1.1–1.16×
/// the whole ones at 1920×1080 on llvmpipe). Both draw the same texels.
const MASKED_UP_TO: f64 = 0.75;

/// A pipeline of `module`'s `vertex` and `fragment` entry points drawing
/// into the mask's depth format, passing every depth test, writing depth
/// where `writes_depth`; `colour` the pass's colour targets it leaves alone.
fn depth_pipeline(
    device: &wgpu::Device,
    (layout, module): (&wgpu::PipelineLayout, &wgpu::ShaderModule),
    (vertex, fragment): (&str, &str),
    writes_depth: bool,
    colour: &[Option<wgpu::ColorTargetState>],
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(vertex),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(vertex),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: Default::default(),
        depth_stencil: Some(wgpu::DepthStencilState {
            depth_write_enabled: Some(writes_depth),
            depth_compare: Some(wgpu::CompareFunction::Always),
            ..mask_test()
        }),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(fragment),
            compilation_options: Default::default(),
            targets: colour,
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A depth texture of `size` to draw into (the mask's format), and its view.
fn depth_view(device: &wgpu::Device, label: &str, size: (u32, u32)) -> wgpu::TextureView {
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: MASK_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    texture.create_view(&Default::default())
}

impl LiveTilesPipelines {
    /// The pipelines, where the adapter lets a fragment shader store into a
    /// buffer (every Vulkan, Metal and DX12 adapter does); `None` where it
    /// cannot, and passes on live tiles are then drawn whole.
    pub fn new(gpu: &GpuContext) -> Result<Option<Self>, GraphError> {
        let flags = gpu.adapter.get_downlevel_capabilities().flags;
        if !flags.contains(wgpu::DownlevelFlags::FRAGMENT_WRITABLE_STORAGE) {
            return Ok(None);
        }
        Ok(Some(gpu.scoped("building the live tiles' pipelines", |device| {
            let census_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("tile census"),
                entries: &[
                    texture_entry(0, false, wgpu::TextureViewDimension::D2),
                    storage_entry(1, false, wgpu::ShaderStages::FRAGMENT | wgpu::ShaderStages::COMPUTE),
                ],
            });
            let both = wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::COMPUTE;
            let mask_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("tile mask"),
                entries: &[
                    storage_entry(0, true, both),
                    wgpu::BindGroupLayoutEntry {
                        binding: 1,
                        visibility: both,
                        ty: wgpu::BindingType::Buffer {
                            ty: wgpu::BufferBindingType::Uniform,
                            has_dynamic_offset: false,
                            min_binding_size: None,
                        },
                        count: None,
                    },
                    storage_entry(2, false, wgpu::ShaderStages::COMPUTE),
                ],
            });
            let marks_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("tile marks"),
                entries: &[storage_entry(0, false, wgpu::ShaderStages::FRAGMENT)],
            });
            let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("live_tiles.wgsl"),
                source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/live_tiles.wgsl").into()),
            });
            let census_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("tile census"),
                bind_group_layouts: &[Some(&census_layout)],
                immediate_size: 0,
            });
            let mask_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("tile mask"),
                bind_group_layouts: &[None, Some(&mask_layout)],
                immediate_size: 0,
            });
            let compute = |layout: &wgpu::PipelineLayout, entry: &str| {
                device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(entry),
                    layout: Some(layout),
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    cache: None,
                })
            };
            let mark = depth_pipeline(device, (&census_pipeline_layout, &module), ("vs_census", "fs_mark"), false, &[]);
            Self {
                mark,
                rows: compute(&census_pipeline_layout, "rows"),
                columns: compute(&census_pipeline_layout, "columns"),
                count: compute(&mask_pipeline_layout, "count"),
                census_layout,
                mask_layout,
                marks_layout,
                module,
                mask_pipeline_layout,
            }
        })?))
    }

    /// The census of pass `name`'s `target`.
    pub fn census(&self, gpu: &GpuContext, name: &str, target: &Target) -> Result<TileCensus, GraphError> {
        let (across, down) = tiles_of(target.size);
        Ok(gpu.scoped(&format!("building the tile census of pass {name}"), |device| {
            // Cleared before each census: row 0 and column 0 stay zero.
            let table = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("tile census"),
                size: u64::from(across + 1) * u64::from(down + 1) * 4,
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::COPY_SRC,
                mapped_at_creation: false,
            });
            let attachment = depth_view(device, "tile census", target.size);
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("tile census"),
                layout: &self.census_layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&target.view) },
                    wgpu::BindGroupEntry { binding: 1, resource: table.as_entire_binding() },
                ],
            });
            let readback = word_buffer(device, "tile census readback", wgpu::BufferUsages::MAP_READ);
            let marks_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("tile marks"),
                layout: &self.marks_layout,
                entries: &[wgpu::BindGroupEntry { binding: 0, resource: table.as_entire_binding() }],
            });
            TileCensus { group, marks_group, table, attachment, readback, size: target.size }
        })?)
    }

    /// Records `census` of its pass's texture as it now is, timed from the
    /// marking's start to the sums' end in `timer`'s slot `slot`, where
    /// given. Where the pass `marked` its tiles as it drew (into the table
    /// `TileCensus::clear` emptied first), only the sums are left to do.
    pub fn record_census(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        census: &TileCensus,
        marked: bool,
        timer: Option<(&crate::gpu::PassTimer, u32)>,
    ) {
        let (across, down) = tiles_of(census.size);
        let (start, end) = match timer {
            Some((timer, slot)) if marked => (None, Some(timer.compute_writes(slot))),
            Some((timer, slot)) => {
                let (start, end) = timer.split_writes(slot);
                (Some(start), Some(end))
            }
            None => (None, None),
        };
        if !marked {
            census.clear(encoder);
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("tile census"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &census.attachment,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes: start,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.mark);
            pass.set_bind_group(0, &census.group, &[]);
            pass.draw(0..3, 0..1);
        }
        let mut pass = encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("tile sums"), timestamp_writes: end });
        pass.set_bind_group(0, &census.group, &[]);
        pass.set_pipeline(&self.rows);
        pass.dispatch_workgroups(down.div_ceil(64), 1, 1);
        pass.set_pipeline(&self.columns);
        pass.dispatch_workgroups(across.div_ceil(64), 1, 1);
        drop(pass);
        let last = (u64::from(across + 1) * u64::from(down + 1) - 1) * 4;
        encoder.copy_buffer_to_buffer(&census.table, last, &census.readback, 0, 4);
    }

    /// The mask of pass `name`, whose `target` reads `census`'s pass
    /// within `reach` of its texels, drawn into `format`.
    pub fn mask(
        &self,
        gpu: &GpuContext,
        name: &str,
        target: &Target,
        census: &TileCensus,
        reach: [f32; 2],
    ) -> Result<TileMask, GraphError> {
        let (across, down) = tiles_of(target.size);
        let geometry = TileGeometry { size: target.size, of_size: census.size, reach };
        Ok(gpu.scoped(&format!("building the tile mask of pass {name}"), |device| {
            let mut facts = Vec::with_capacity(24);
            for value in [target.size.0, target.size.1, census.size.0, census.size.1] {
                facts.extend_from_slice(&value.to_le_bytes());
            }
            for value in reach {
                facts.extend_from_slice(&value.to_le_bytes());
            }
            let uniform = wgpu::util::DeviceExt::create_buffer_init(
                device,
                &wgpu::util::BufferInitDescriptor {
                    label: Some("tile mask"),
                    contents: &facts,
                    usage: wgpu::BufferUsages::UNIFORM,
                },
            );
            let live = word_buffer(device, "live tiles", wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC);
            let readback = word_buffer(device, "live tiles readback", wgpu::BufferUsages::MAP_READ);
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("tile mask"),
                layout: &self.mask_layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: census.table.as_entire_binding() },
                    wgpu::BindGroupEntry { binding: 1, resource: uniform.as_entire_binding() },
                    wgpu::BindGroupEntry { binding: 2, resource: live.as_entire_binding() },
                ],
            });
            let depth = depth_view(device, "tile mask", target.size);
            // The pass's colour attachment is in the pass: the quads leave it alone.
            let colour = wgpu::ColorTargetState {
                format: target.drawn_format,
                blend: None,
                write_mask: wgpu::ColorWrites::empty(),
            };
            let shaders = (&self.mask_pipeline_layout, &self.module);
            let pipeline = depth_pipeline(device, shaders, ("vs_tile", "fs_tile"), true, &[Some(colour)]);
            TileMask {
                geometry,
                pipeline,
                group,
                depth,
                tiles: across * down,
                live,
                readback,
                last_live: AtomicU32::new(u32::MAX),
                masked: AtomicBool::new(true),
                whole_frames: AtomicU32::new(0),
            }
        })?)
    }

    /// Records counting `mask`'s live tiles, for `TileMask::read_live` after the frame.
    pub fn record_count(&self, encoder: &mut wgpu::CommandEncoder, mask: &TileMask) {
        encoder.clear_buffer(&mask.live, 0, None);
        {
            let mut pass = encoder
                .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("live tiles"), timestamp_writes: None });
            pass.set_pipeline(&self.count);
            pass.set_bind_group(1, &mask.group, &[]);
            pass.dispatch_workgroups(mask.tiles.div_ceil(64), 1, 1);
        }
        encoder.copy_buffer_to_buffer(&mask.live, 0, &mask.readback, 0, 4);
    }
}

impl TileCensus {
    /// Reads its table back (after the frame that recorded it has finished).
    fn read_table(&self, gpu: &GpuContext) -> Result<Vec<u32>, GraphError> {
        let bytes = self.table.size();
        let buffer = gpu.scoped("copying a tile census for reading", |device| {
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("tile census copy"),
                size: bytes,
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let mut encoder = device.create_command_encoder(&Default::default());
            encoder.copy_buffer_to_buffer(&self.table, 0, &buffer, 0, bytes);
            gpu.queue.submit([encoder.finish()]);
            buffer
        })?;
        Ok(crate::gpu::read_mapped(gpu, &buffer, bytes, |mapped| bytemuck::cast_slice(mapped).to_vec())?)
    }

    /// How many entries a row of its table holds: its tiles across, and one.
    pub fn width(&self) -> u32 {
        tiles_of(self.size).0 + 1
    }

    /// Records emptying the table: before its pass draws, where the pass marks its own tiles.
    pub fn clear(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.clear_buffer(&self.table, 0, None);
    }

    /// Whether no tile had colour, once the frame that recorded the census has finished.
    pub fn read_all_zero(&self, gpu: &GpuContext) -> Result<bool, GraphError> {
        let marked = read_word(gpu, &self.readback)?;
        Ok(marked == 0)
    }
}

impl TileMask {
    /// Which of its tiles `census` (of the pass it reads) makes live.
    pub fn map(&self, gpu: &GpuContext, census: &TileCensus) -> Result<LiveTileMap, GraphError> {
        let table = census.read_table(gpu)?;
        let (across, down) = tiles_of(self.geometry.size);
        let live =
            (0..down).flat_map(|y| (0..across).map(move |x| (x, y))).map(|tile| self.geometry.is_live(&table, tile));
        Ok(LiveTileMap {
            size: self.geometry.size,
            tile: TILE,
            live: live.collect(),
            drawn_whole: !self.masks_this_frame(),
        })
    }

    /// Decides, before the frame's first band, whether the frame draws
    /// through the mask: unless the last count found more than
    /// `MASKED_UP_TO` of the tiles live. Kept for its other bands (a frame
    /// drawn whole may not clear its texture, which the mask's bands count
    /// on) and for the report: `masks_this_frame`.
    pub fn decide_drawing(&self) {
        let live = self.last_live.load(Ordering::Relaxed);
        let masked = live == u32::MAX || f64::from(live) <= MASKED_UP_TO * f64::from(self.tiles);
        self.masked.store(masked, Ordering::Relaxed);
        let whole = if masked { 0 } else { self.whole_frames.load(Ordering::Relaxed) + 1 };
        self.whole_frames.store(whole, Ordering::Relaxed);
    }

    /// Whether this frame draws through the mask (`decide_drawing`).
    pub fn masks_this_frame(&self) -> bool {
        self.masked.load(Ordering::Relaxed)
    }

    /// Whether this frame counts its live tiles: through the mask every
    /// frame, drawn whole every `WHOLE_FRAMES_PER_COUNT`th (after `decide_drawing`).
    pub fn counts_this_frame(&self) -> bool {
        self.whole_frames.load(Ordering::Relaxed).is_multiple_of(WHOLE_FRAMES_PER_COUNT)
    }

    /// What a frame drawn whole without counting reports: every tile.
    pub fn drawn_whole(&self) -> Option<[u32; 2]> {
        (!self.masked.load(Ordering::Relaxed)).then_some([self.tiles, self.tiles])
    }

    /// Draws the mask into the depth attachment of `pass`, which must then
    /// draw with `mask_test`.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(1, &self.group, &[]);
        pass.draw(0..6, 0..self.tiles);
    }

    /// How many of its tiles the last frame that counted them drew (all
    /// where it drew whole), and of how many; the count decides the next frame's drawing.
    pub fn read_live(&self, gpu: &GpuContext) -> Result<[u32; 2], GraphError> {
        let live = read_word(gpu, &self.readback)?;
        self.last_live.store(live, Ordering::Relaxed);
        let drawn = if self.masked.load(Ordering::Relaxed) { live } else { self.tiles };
        Ok([drawn, self.tiles])
    }
}
