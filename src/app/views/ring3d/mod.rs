//! The 3D ring view (issue 7): the gapped ring as a solid of its true
//! cross-section inside a translucent liner, its face coloured by film
//! pressure or thickness, deflected by Δ(θ) × a factor along the timeline,
//! or animating a natural mode; drawn by wgpu through an egui-wgpu paint
//! callback (WebGL2-compatible shaders).
//!
//! [`mesh`]: geometry; [`camera`]: the orbit camera; [`scene`]: the model's
//! data mapped onto the mesh; [`render`]: pipelines and the callback;
//! [`view`]: the tab. [`install`] registers the renderer at app creation.

pub mod camera;
pub mod mesh;
pub mod render;
pub mod scene;
pub mod view;

pub use render::install;
pub use view::{Ring3dData, Ring3dView, Show};

impl crate::app::ExplorerApp {
    /// Installs the 3D view's renderer into eframe's wgpu render state, if
    /// there is one (call it where the app is created).
    pub fn with_3d(mut self, cc: &eframe::CreationContext<'_>) -> Self {
        self.ring3d.gpu = install(cc.wgpu_render_state.as_ref());
        self
    }
}
