//! The viewer's frame as a pipeline of steps over plain data, free of the window:
//!
//! 1. [`shown::advance`]: the timeline moves on;
//! 2. [`shown::pose`]: the character's pose (with [`springs::step`]: the spring bones, and
//!    [`expressions::apply`]: the VRM expressions),
//!    morph weights, joints and the hovered one;
//! 3. [`panels::run`]: the egui panels edit the [`state::ViewerState`];
//! 4. [`shown::reframe`] and [`items::build`]: the camera framed, and what the 3D view shows
//!    as the renderer's items (character or crowd, metaballs, grid, overlays);
//! 5. the renderer draws the items and egui paints the panels (`app`'s surface glue).
//!
//! A new feature adds a state field, a panel function and an item producer.

pub mod colliders;
pub mod expressions;
pub mod handles;
pub mod ik;
pub mod items;
pub mod log;
pub mod metaballs;
pub mod motion;
pub mod panels;
pub mod shown;
pub mod springs;
pub mod state;
pub mod vertex_pick;
