//! GPU errors outside an error scope: one that recurs every frame is reported once, with a count.
use smush_viewer::gpu::GpuContext;

/// A buffer wgpu refuses (mapped both for reading and for writing), as a stand-in for a draw
/// the device refuses every frame.
fn refused_operation(ctx: &GpuContext) {
    let _ = ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("refused every frame"),
        size: 16,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::MAP_WRITE,
        mapped_at_creation: false,
    });
}

#[test]
fn an_error_that_recurs_every_frame_is_reported_once_with_its_count() {
    // A private device: the errors provoked here must not reach the shared renderer's tests.
    let ctx = GpuContext::new().unwrap();
    for _ in 0..5 {
        refused_operation(&ctx);
    }
    let errors = ctx.take_errors();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    assert_eq!(errors[0].count, 5);
    assert!(
        errors[0].message.contains("refused every frame"),
        "the message names the object: {}",
        errors[0].message
    );
    assert!(errors[0].to_string().ends_with("(reported 5 times)"));

    // Later frames with the same error report nothing new; the count goes on.
    for _ in 0..3 {
        refused_operation(&ctx);
    }
    assert!(ctx.take_errors().is_empty());
    assert!(ctx.check_errors().is_ok());
    let all = ctx.all_errors();
    assert_eq!((all.len(), all[0].count), (1, 8));

    // A new input starts clean: the same error is its error again, once.
    ctx.clear_errors();
    refused_operation(&ctx);
    refused_operation(&ctx);
    let message = ctx.check_errors().unwrap_err().to_string();
    assert!(message.contains("refused every frame"), "{message}");
    assert!(message.ends_with("(reported 2 times)"), "{message}");
    assert_eq!(message.lines().count(), 1, "{message}");
}
