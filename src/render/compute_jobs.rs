//! One compute dispatch over a list of jobs, shared by the normal-field and
//! fur passes: the job indices go up as a storage buffer, one workgroup row
//! per job, inside a timed span (GPU timestamps when the adapter has them).

use bevy::render::diagnostic::RecordDiagnostics;
use bevy::render::render_resource::{
    BindGroup, Buffer, BufferInitDescriptor, BufferUsages, ComputePassDescriptor, ComputePipeline,
};
use bevy::render::renderer::{RenderContext, RenderDevice};

/// A pass over `jobs`: workgroups `(columns, jobs.len())`.
pub struct ComputeJobs<'a> {
    /// Label of the jobs buffer and of the timed span.
    pub label: &'static str,
    /// The pipeline run.
    pub pipeline: &'a ComputePipeline,
    /// One index per job (the row's `workgroup_id.y` reads `jobs[y]`).
    pub jobs: &'a [u32],
    /// Workgroups along x: enough for the largest job.
    pub columns: u32,
    /// Bind group 1, shared with the shape pass.
    pub shared: &'a BindGroup,
}

impl ComputeJobs<'_> {
    /// Uploads the jobs, makes group 0 with `group0(jobs_buffer)`, dispatches.
    pub fn dispatch(
        self,
        ctx: &mut RenderContext,
        device: &RenderDevice,
        group0: impl FnOnce(&Buffer) -> BindGroup,
    ) {
        let jobs = device.create_buffer_with_data(&BufferInitDescriptor {
            label: Some(self.label),
            contents: bytemuck::cast_slice(self.jobs),
            usage: BufferUsages::STORAGE,
        });
        let bind_group = group0(&jobs);
        let diagnostics = ctx.diagnostic_recorder();
        let diagnostics = diagnostics.as_deref();
        let mut pass = ctx
            .command_encoder()
            .begin_compute_pass(&ComputePassDescriptor::default());
        let span = diagnostics.pass_span(&mut pass, self.label);
        pass.set_pipeline(self.pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.set_bind_group(1, self.shared, &[]);
        pass.dispatch_workgroups(self.columns, self.jobs.len() as u32, 1);
        span.end(&mut pass);
    }
}
