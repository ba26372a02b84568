//! GPU time per pass from timestamp queries, where the adapter has them
//! (lavapipe does). Without them a pass simply has no time.

use super::{GpuContext, GpuError};

/// Two timestamps (begin, end) for each of up to `capacity` passes.
pub struct PassTimer {
    query_set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    capacity: u32,
    period_ns: f64,
}

impl PassTimer {
    /// A timer for `capacity` passes, or `None` where timestamps are not supported.
    pub fn new(gpu: &GpuContext, capacity: u32) -> Option<Self> {
        if capacity == 0 || !gpu.device.features().contains(wgpu::Features::TIMESTAMP_QUERY) {
            return None;
        }
        let count = capacity * 2;
        let size = u64::from(count) * 8;
        let query_set = gpu.device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("pass timestamps"),
            ty: wgpu::QueryType::Timestamp,
            count,
        });
        let resolve = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamp resolve"),
            size,
            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamp readback"),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Some(Self { query_set, resolve, readback, capacity, period_ns: f64::from(gpu.queue.get_timestamp_period()) })
    }

    /// How many passes this timer can time.
    pub(crate) fn capacity(&self) -> u32 {
        self.capacity
    }

    /// The timestamp writes for the render pass in slot `slot`.
    pub fn writes(&self, slot: u32) -> wgpu::RenderPassTimestampWrites<'_> {
        wgpu::RenderPassTimestampWrites {
            query_set: &self.query_set,
            beginning_of_pass_write_index: Some(slot * 2),
            end_of_pass_write_index: Some(slot * 2 + 1),
        }
    }

    /// The same for a compute pass.
    pub(crate) fn compute_writes(&self, slot: u32) -> wgpu::ComputePassTimestampWrites<'_> {
        wgpu::ComputePassTimestampWrites {
            query_set: &self.query_set,
            beginning_of_pass_write_index: Some(slot * 2),
            end_of_pass_write_index: Some(slot * 2 + 1),
        }
    }

    /// Slot `slot` timed from the start of a render pass to the end of a
    /// compute pass after it: the writes of each.
    pub(crate) fn split_writes(
        &self,
        slot: u32,
    ) -> (wgpu::RenderPassTimestampWrites<'_>, wgpu::ComputePassTimestampWrites<'_>) {
        (
            wgpu::RenderPassTimestampWrites {
                query_set: &self.query_set,
                beginning_of_pass_write_index: Some(slot * 2),
                end_of_pass_write_index: None,
            },
            wgpu::ComputePassTimestampWrites {
                query_set: &self.query_set,
                beginning_of_pass_write_index: None,
                end_of_pass_write_index: Some(slot * 2 + 1),
            },
        )
    }

    /// Records the copy of the first `used` slots' timestamps for reading.
    pub fn resolve(&self, encoder: &mut wgpu::CommandEncoder, used: u32) {
        if used == 0 {
            return;
        }
        encoder.resolve_query_set(&self.query_set, 0..used * 2, &self.resolve, 0);
        encoder.copy_buffer_to_buffer(&self.resolve, 0, &self.readback, 0, u64::from(used) * 16);
    }

    /// Milliseconds of each of the first `used` slots, after the work was submitted.
    pub(crate) fn read_ms(&self, gpu: &GpuContext, used: u32) -> Result<Vec<f64>, GpuError> {
        if used == 0 {
            return Ok(Vec::new());
        }
        let stamps: Vec<u64> = super::read_mapped(gpu, &self.readback, u64::from(used) * 16, |mapped| {
            mapped
                .chunks_exact(8)
                .map(|bytes| {
                    u64::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3], bytes[4], bytes[5], bytes[6], bytes[7]])
                })
                .collect()
        })?;
        Ok(stamps.chunks_exact(2).map(|pair| pair[1].saturating_sub(pair[0]) as f64 * self.period_ns / 1e6).collect())
    }
}
