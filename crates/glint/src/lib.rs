//! glint: a fast ray tracer for NFF scenes and the Standard Procedural
//! Databases, keeping the classic efficiency schemes as measurable options.
//!
//! Data flows `formats` → `SceneBuilder` → `Scene` → `PreparedScene`
//! (`geometry` + `accel`) → `render` → image.
//! The library never prints and never exits; errors are `glint::Error`.

pub mod accel;
pub mod compare;
pub mod error;
pub mod formats;
pub mod geometry;
pub mod math;
pub mod prepared;
pub mod render;
pub mod scene;
pub mod shapes;
pub mod spd;
pub mod stats;
pub mod texture;

pub use accel::{Accel, AccelKind};
pub use error::{Error, Result};
pub use geometry::{CompileOptions, Geometry, PolygonMode, TriangleTest};
pub use math::{Aabb, Color, Ray, Vec3};
pub use prepared::PreparedScene;
pub use render::{render, Image, RenderSettings, Window};
pub use scene::{Camera, Light, Material, Node, Scene, SceneBuilder, Surface};
pub use shapes::Shape;
pub use stats::{Counters, StatsReport};
