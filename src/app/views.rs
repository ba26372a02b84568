//! The on-screen textures of the passes: one display texture per place a
//! pass is shown (the viewport, each inspector cell), redrawn on the GPU only
//! when its pass produced a new frame or its display settings changed. What
//! was shown in a frame is the renderer's demand in the next. And a frozen
//! copy of a pass's texture (the inspector's pinned snapshot).

use std::collections::{BTreeSet, HashMap};

use super::display::{DISPLAY_FORMAT, DisplayPipeline, DisplaySettings};
use super::workbench::Workbench;

struct View {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    id: egui::TextureId,
    /// (generation, pass, settings) last drawn.
    drawn: Option<(u64, String, DisplaySettings)>,
}

/// Every view of a pass texture the editor shows.
/// What a panel that draws textures works with: the state it edits, the
/// views it draws through, and eframe's wgpu state they register with.
pub struct TextureCanvas<'a> {
    pub workbench: &'a mut Workbench,
    pub views: &'a mut Views,
    pub render_state: &'a egui_wgpu::RenderState,
}

pub struct Views {
    pipeline: DisplayPipeline,
    views: HashMap<String, View>,
    /// The passes shown since the last `take_shown`.
    shown: BTreeSet<String>,
    /// The places drawn since the last `release_undrawn`.
    drawn_slots: BTreeSet<String>,
}

/// A shown texture: its egui id and its size in texels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shown {
    pub id: egui::TextureId,
    pub size: (u32, u32),
}

impl Views {
    pub fn new(workbench: &Workbench) -> Result<Self, crate::gpu::GpuError> {
        Ok(Self {
            pipeline: DisplayPipeline::new(&workbench.gpu)?,
            views: HashMap::new(),
            shown: BTreeSet::new(),
            drawn_slots: BTreeSet::new(),
        })
    }

    /// Counts `pass` as shown without drawing it (a table of its values).
    pub(crate) fn mark_shown(&mut self, pass: &str) {
        self.shown.insert(pass.to_string());
    }

    /// Frees the views of places not drawn since the last call (a pass
    /// removed, a cell no longer in the grid, a tab behind another), so that
    /// what the editor holds on the GPU follows what it shows.
    pub(crate) fn release_undrawn(&mut self, render_state: &egui_wgpu::RenderState) {
        let drawn = std::mem::take(&mut self.drawn_slots);
        let undrawn: Vec<String> = self.views.keys().filter(|slot| !drawn.contains(*slot)).cloned().collect();
        if undrawn.is_empty() {
            return;
        }
        let mut renderer = render_state.renderer.write();
        for slot in undrawn {
            if let Some(view) = self.views.remove(&slot) {
                renderer.free_texture(&view.id);
            }
        }
    }

    /// The passes shown since the last call: what the panels need rendered.
    pub(crate) fn take_shown(&mut self) -> BTreeSet<String> {
        std::mem::take(&mut self.shown)
    }

    /// The texture for the place `slot` showing `pass` with `settings`,
    /// drawn if anything changed; `None` if the pass has no texture. While a
    /// frame under way has still to write the pass, the place keeps what it
    /// last drew (nothing where it drew nothing yet): never half a picture.
    pub fn show(
        &mut self,
        slot: &str,
        pass: &str,
        settings: &DisplaySettings,
        workbench: &Workbench,
        render_state: &egui_wgpu::RenderState,
    ) -> Option<Shown> {
        self.shown.insert(pass.to_string());
        let renderer = workbench.renderer()?;
        if renderer.is_pending(pass) {
            self.drawn_slots.insert(slot.to_string());
            let view = self.views.get(slot)?;
            let drew_pass = view.drawn.as_ref().is_some_and(|(_, key, _)| key == pass);
            return drew_pass.then(|| Shown { id: view.id, size: (view.texture.width(), view.texture.height()) });
        }
        let source = renderer.texture(pass)?;
        self.show_texture(slot, pass, source, settings, workbench, render_state)
    }

    /// As `show`, for a texture that is not a pass's (a pinned snapshot);
    /// `key` tells its contents apart.
    pub(crate) fn show_texture(
        &mut self,
        slot: &str,
        key: &str,
        source: &wgpu::Texture,
        settings: &DisplaySettings,
        workbench: &Workbench,
        render_state: &egui_wgpu::RenderState,
    ) -> Option<Shown> {
        self.drawn_slots.insert(slot.to_string());
        let size = (source.width(), source.height());
        let gpu = &workbench.gpu;
        let needs_new = self.views.get(slot).is_none_or(|view| (view.texture.width(), view.texture.height()) != size);
        if needs_new {
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(slot),
                size: source.size(),
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: DISPLAY_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            });
            let view = texture.create_view(&Default::default());
            let mut renderer = render_state.renderer.write();
            let id = match self.views.get(slot) {
                Some(old) => {
                    renderer.update_egui_texture_from_wgpu_texture(
                        &gpu.device,
                        &view,
                        wgpu::FilterMode::Nearest,
                        old.id,
                    );
                    old.id
                }
                None => renderer.register_native_texture(&gpu.device, &view, wgpu::FilterMode::Nearest),
            };
            self.views.insert(slot.to_string(), View { texture, view, id, drawn: None });
        }
        let view = self.views.get_mut(slot)?;
        let wanted = (workbench.generation, key.to_string(), *settings);
        if view.drawn.as_ref() != Some(&wanted) {
            if let Err(error) = self.pipeline.draw(gpu, source, &view.view, settings) {
                log::error!("{error}");
                return None;
            }
            view.drawn = Some(wanted);
        }
        Some(Shown { id: view.id, size })
    }
}

/// A copy of `texture` that later frames do not change.
pub(crate) fn copy_texture(workbench: &Workbench, texture: &wgpu::Texture) -> wgpu::Texture {
    let device = &workbench.gpu.device;
    let copy = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("pinned snapshot"),
        size: texture.size(),
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: texture.format(),
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_texture(texture.as_image_copy(), copy.as_image_copy(), texture.size());
    workbench.gpu.queue.submit([encoder.finish()]);
    copy
}
