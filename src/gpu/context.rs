//! Creating the device, and keeping wgpu's validation errors from panicking.
//!
//! wgpu's default handler for errors outside an error scope panics. Here every
//! piece of work that can fail runs inside a validation scope whose error is
//! returned as a `Result`; anything that still escapes is logged by the
//! uncaptured-error handler and kept, so the next scope reports it too.

use std::sync::{Arc, Mutex};

/// Why the GPU could not be used.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// No adapter at all: nothing to render with.
    #[error(
        "no GPU adapter found ({0}). On a machine without a GPU install Mesa's software Vulkan driver \
         (Debian/Ubuntu: apt-get install mesa-vulkan-drivers), or choose a backend with WGPU_BACKEND"
    )]
    NoAdapter(String),
    /// The adapter refused to make a device.
    #[error("the adapter {adapter} could not create a device: {reason}")]
    NoDevice { adapter: String, reason: String },
    /// wgpu reported a validation or out-of-memory error while doing `action`.
    #[error("GPU error while {action}: {message}")]
    Validation { action: String, message: String },
    /// Mapping a buffer for reading failed.
    #[error("GPU readback failed: {0}")]
    Readback(String),
    /// The device is gone (a driver reset, a timeout, an unplugged GPU):
    /// nothing more runs on it.
    #[error("the GPU was lost ({0}); nothing more can run on this device")]
    DeviceLost(String),
}

/// The device the passes need from `adapter`: timestamp queries (pass
/// timing), filterable 32-bit float textures and, on Vulkan, SPIR-V taken
/// as written, where the adapter has them, and its own texture size limit.
/// The editor asks eframe for the same.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    let mut wanted = wgpu::Features::TIMESTAMP_QUERY | wgpu::Features::FLOAT32_FILTERABLE;
    // SPIR-V handed to the driver as written, where a pass's short loops are marked (`shader::driver_spirv`).
    if adapter.get_info().backend == wgpu::Backend::Vulkan {
        wanted |= wgpu::Features::PASSTHROUGH_SHADERS;
    }
    let limits = adapter.limits();
    wgpu::DeviceDescriptor {
        label: Some("shaderlab"),
        required_features: adapter.features() & wanted,
        required_limits: wgpu::Limits {
            max_texture_dimension_2d: limits.max_texture_dimension_2d,
            max_buffer_size: limits.max_buffer_size,
            max_storage_buffer_binding_size: limits.max_storage_buffer_binding_size,
            max_sampled_textures_per_shader_stage: limits.max_sampled_textures_per_shader_stage,
            max_samplers_per_shader_stage: limits.max_samplers_per_shader_stage,
            ..wgpu::Limits::default()
        },
        ..Default::default()
    }
}

/// Picks the adapter named by `WGPU_ADAPTER_NAME` (a case-insensitive part
/// of its name), or else wgpu's default. wgpu's own helper panics when the
/// name matches nothing; this says which adapters there are instead.
async fn choose_adapter(instance: &wgpu::Instance) -> Result<wgpu::Adapter, GpuError> {
    if let Ok(wanted) = std::env::var("WGPU_ADAPTER_NAME") {
        let adapters = instance.enumerate_adapters(wgpu::Backends::all()).await;
        let names: Vec<String> = adapters.iter().map(|adapter| adapter.get_info().name).collect();
        return adapters
            .into_iter()
            .find(|adapter| adapter.get_info().name.to_lowercase().contains(&wanted.to_lowercase()))
            .ok_or_else(|| {
                GpuError::NoAdapter(format!("WGPU_ADAPTER_NAME={wanted} matches none of [{}]", names.join(", ")))
            });
    }
    instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::from_env().unwrap_or(wgpu::PowerPreference::HighPerformance),
            ..Default::default()
        })
        .await
        .map_err(|error| GpuError::NoAdapter(error.to_string()))
}

/// The one wgpu device that every pass (and later the editor) uses. A
/// clone is the same device, sharing its error log and its lost state.
#[derive(Clone)]
pub struct GpuContext {
    pub instance: wgpu::Instance,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// Errors that escaped every error scope, oldest first.
    uncaptured: Arc<Mutex<Vec<String>>>,
    /// Why the device was lost, once it has been.
    lost: Arc<Mutex<Option<String>>>,
}

impl GpuContext {
    /// Makes a device without a window. `WGPU_BACKEND` (vulkan, gl, metal,
    /// dx12) and `WGPU_ADAPTER_NAME` choose among adapters, as in wgpu's own
    /// tools; otherwise the default (high-performance) adapter of the primary
    /// backends is taken, and OpenGL only where they have none.
    pub fn new_headless() -> Result<Self, GpuError> {
        let chosen_by_env = wgpu::Backends::from_env().is_some();
        let make_instance = |backends: wgpu::Backends| {
            let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
            if !chosen_by_env {
                descriptor.backends = backends;
            }
            wgpu::Instance::new(descriptor)
        };
        let mut instance = make_instance(wgpu::Backends::PRIMARY);
        let mut adapter = pollster::block_on(choose_adapter(&instance));
        if adapter.is_err() && !chosen_by_env {
            instance = make_instance(wgpu::Backends::all());
            adapter = pollster::block_on(choose_adapter(&instance));
        }
        let adapter = adapter?;
        let info = adapter.get_info();
        let adapter_name = format!("{} ({:?})", info.name, info.backend);

        let (device, queue) = pollster::block_on(adapter.request_device(&device_descriptor(&adapter)))
            .map_err(|error| GpuError::NoDevice { adapter: adapter_name, reason: error.to_string() })?;
        Ok(Self::from_parts(instance, adapter, device, queue))
    }

    /// Wraps a device made elsewhere (eframe's render state) and installs the
    /// handler that keeps uncaptured errors from panicking.
    pub(crate) fn from_parts(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
        device: wgpu::Device,
        queue: wgpu::Queue,
    ) -> Self {
        let uncaptured = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
            let message = error.to_string();
            log::error!("uncaptured GPU error: {message}");
            if let Ok(mut errors) = sink.lock() {
                errors.push(message);
            }
        }));
        let lost = Arc::new(Mutex::new(None));
        let lost_sink = Arc::clone(&lost);
        device.set_device_lost_callback(move |reason, message| {
            log::error!("the GPU was lost: {reason:?} {message}");
            if let Ok(mut lost) = lost_sink.lock() {
                *lost = Some(if message.is_empty() { format!("{reason:?}") } else { format!("{reason:?}: {message}") });
            }
        });
        Self { instance, adapter, device, queue, uncaptured, lost }
    }

    /// Why the device was lost, if it has been.
    pub fn lost(&self) -> Option<String> {
        self.lost.lock().map_or_else(|poisoned| poisoned.into_inner().clone(), |lost| lost.clone())
    }

    /// Asks wgpu, without waiting, to notice a loss (its callback runs when
    /// the device is polled or work is submitted), then says why it was lost.
    pub(crate) fn poll_lost(&self) -> Option<String> {
        if self.lost().is_none() {
            // An error here is the loss itself or nothing to poll; either way `lost` tells.
            let _ = self.device.poll(wgpu::PollType::Poll);
        }
        self.lost()
    }

    /// An error if the device is lost: work on it would fail or hang.
    fn check_alive(&self) -> Result<(), GpuError> {
        self.lost().map_or(Ok(()), |reason| Err(GpuError::DeviceLost(reason)))
    }

    /// The adapter's name, as `--json` and the manifest report it.
    pub fn adapter_name(&self) -> String {
        self.adapter.get_info().name
    }

    /// The backend in use, in lower case (`vulkan`, `gl`, …).
    pub fn backend_name(&self) -> String {
        self.adapter.get_info().backend.to_string().to_lowercase()
    }

    /// True when the adapter is a CPU (software) renderer such as lavapipe.
    pub fn is_software(&self) -> bool {
        self.adapter.get_info().device_type == wgpu::DeviceType::Cpu
    }

    /// Whether a pass's module may reach the driver as SPIR-V written here
    /// (`shader::driver_spirv`): a Vulkan device that takes it as written,
    /// unless `SHADERLAB_DRIVER_SPIRV=wgpu` asks for wgpu's writing alone
    /// (to compare the two).
    pub fn takes_written_spirv(&self) -> bool {
        self.device.features().contains(wgpu::Features::PASSTHROUGH_SHADERS)
            && self.adapter.get_info().backend == wgpu::Backend::Vulkan
            && std::env::var("SHADERLAB_DRIVER_SPIRV").as_deref() != Ok("wgpu")
    }

    /// Runs `work` inside a validation and an out-of-memory scope and turns
    /// any error they catch, or any uncaptured error since the last call,
    /// into a `GpuError::Validation` naming `action`.
    pub fn scoped<T>(&self, action: &str, work: impl FnOnce(&wgpu::Device) -> T) -> Result<T, GpuError> {
        self.check_alive()?;
        let out_of_memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = work(&self.device);
        let validation_error = pollster::block_on(validation.pop());
        let memory_error = pollster::block_on(out_of_memory.pop());
        // A loss during the work shows as errors of every kind: report the loss.
        self.check_alive()?;
        if let Some(error) = validation_error.or(memory_error) {
            return Err(GpuError::Validation { action: action.to_string(), message: error.to_string() });
        }
        self.take_uncaptured(action)?;
        Ok(value)
    }

    /// Reports (once) the errors that escaped every scope.
    pub(crate) fn take_uncaptured(&self, action: &str) -> Result<(), GpuError> {
        let mut errors = self.uncaptured.lock().map_err(|_| GpuError::Validation {
            action: action.to_string(),
            message: "the GPU error log was poisoned by a panic".to_string(),
        })?;
        if errors.is_empty() {
            return Ok(());
        }
        let message = errors.drain(..).collect::<Vec<_>>().join("; ");
        Err(GpuError::Validation { action: action.to_string(), message })
    }

    /// Blocks until the GPU has finished everything submitted so far.
    pub fn wait_idle(&self) -> Result<(), GpuError> {
        self.check_alive()?;
        let polled = self.device.poll(wgpu::PollType::wait_indefinitely());
        self.check_alive()?;
        polled.map(|_| ()).map_err(|error| GpuError::Readback(error.to_string()))
    }
}
