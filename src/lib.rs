//! sinew: a glTF animation viewer. The library holds everything; `main.rs` is the CLI.
//!
//! Data flow: [`scene::import_file`] → [`scene::Scene`] (plain data) → [`anim::pose`] global
//! matrices → joint palettes → [`render::Renderer`] (GPU skinning in the vertex shader), drawn
//! into a window by [`app`] or offscreen by [`headless`].

pub mod anim;
pub mod app;
pub mod assets;
pub mod camera;
pub mod check;
pub mod constraint;
pub mod controls;
pub mod crowd;
pub mod env;
pub mod export;
pub mod file_dialog;
pub mod focus;
pub mod frame_bench;
pub mod headless;
pub mod highlight;
pub mod ik;
pub mod instance;
pub mod items;
pub mod load_bench;
pub mod loader;
pub mod mc;
pub mod model;
pub mod motion;
pub mod playback;
pub mod plot;
pub mod render;
pub mod scene;
pub mod settings;
pub mod skeleton;
pub mod skin;
pub mod spring;
pub mod ui;
pub mod view;
pub mod viewer;
pub mod watch;
pub mod word_hash;
