//! Integration tests on a real device (Mesa lavapipe in CI). All GPU tests share one renderer
//! (pipelines compile once); every test fails on any wgpu validation error.
// Test and tool code: a panic here is a failed run, not a crash in front of a user.
#![allow(clippy::unwrap_used, clippy::expect_used)]
mod animation;
mod animation_cli;
mod bad_input;
mod biases;
mod bloom;
mod check;
mod cli;
mod common;
mod folder_cli;
mod formulas;
mod frame_passes;
mod fuzz_corpus;
mod gltf_import;
mod golden;
mod gpu_errors;
mod material_model;
mod materials_io;
mod model_folder;
mod msaa;
mod passes;
mod prefilter;
mod progress_tty;
mod shader_validation;
mod shading;
mod shadow;
mod shards;
mod stage_lights;
mod viewer;
mod viewer_anim;
mod viewer_features;
mod viewer_list;
mod viewer_panels;
mod viewer_stage;
mod viewer_states;
