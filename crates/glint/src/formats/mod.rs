//! Scene readers and writers, and image readers and writers.

pub mod animation;
pub mod atomic;
mod exr;
pub mod file_access;
pub mod heightfield;
pub mod image;
pub mod jpeg;
pub mod load;
mod netpbm;
pub mod nff;
mod nff_tokens;
pub mod nff_write;
mod pfm;
pub(crate) mod png;
pub mod printf_g;
pub mod rayshade;
pub mod rayshade_write;
pub mod rle;
