//! Scene readers and writers, and image readers and writers.

pub mod animation;
pub mod atomic;
pub mod decimal;
mod exr;
pub mod file_access;
pub mod heightfield;
pub mod image;
pub mod jpeg;
pub mod load;
pub mod mesh;
pub mod mesh_write;
mod netpbm;
pub mod nff;
mod nff_tokens;
pub mod nff_write;
pub mod obj;
pub mod off;
mod pfm;
pub mod ply;
pub(crate) mod png;
pub mod printf_g;
pub mod rayshade;
pub mod rayshade_write;
pub mod rle;
pub mod showcase;
mod whole_file;
