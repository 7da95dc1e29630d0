// The pass floor (render --profile, benches/bench.rs `floor`): the cheapest fullscreen pass, a
// constant colour into an HDR target of the frame's size. Every pass's cost is also stated in
// these units, so a cost reads the same on a faster or slower machine (issue 23).

#import smush::common::{FullscreenOut, fullscreen_triangle}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> FullscreenOut {
    return fullscreen_triangle(index);
}

@fragment
fn fs_floor() -> @location(0) vec4<f32> {
    return vec4<f32>(0.25, 0.5, 0.75, 1.0);
}
