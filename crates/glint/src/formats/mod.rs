//! Scene readers and writers, and image writers.

pub mod atomic;
pub mod image;
pub mod nff;
mod nff_tokens;
pub mod nff_write;
pub mod rayshade;
