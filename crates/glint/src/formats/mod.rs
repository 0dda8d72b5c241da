//! Scene readers and writers, and image writers.

pub mod nff;
