//! Scene readers and writers, and image writers.

pub mod atomic;
pub mod file_access;
pub mod heightfield;
pub mod image;
pub mod load;
pub mod nff;
mod nff_tokens;
pub mod nff_write;
pub mod printf_g;
pub mod rayshade;
pub mod rayshade_write;
