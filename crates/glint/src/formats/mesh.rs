//! What the mesh readers (OFF, OBJ, PLY) have in common: faces become
//! glint's shapes, colours and materials become surfaces, and the whole
//! becomes one object definition with one instance of it in the world,
//! framed by a camera and lit by a light, since none of the three formats
//! carries either.
//!
//! Faces follow the degenerate rules of `scene::primitive_rules`: a face
//! with fewer than three vertices or no area is dropped and counted (one
//! warning names how many and where the first was). A face with a normal
//! at every vertex is a Phong patch (as NFF's `pp`, normalised once, the
//! way the NFF reader does it); a face with none, or with a zero normal at
//! some vertex (glint's convention for flat faces in a mesh that also has
//! smooth ones, which the writers use), is a flat polygon.
//!
//! Framing: the eye looks at the centre of the bounds from
//! `FRAME_EYE_DIRECTION`, far enough that the bounding sphere fits the
//! 45° field of view of a square image, with +y up; the light is a white
//! directional one from `FRAME_LIGHT_DIRECTION`. Mesh scenes use
//! Rayshade's shading rules, so that OBJ's materials map onto surfaces.

use std::collections::HashMap;

use super::nff::unit_normal;
use crate::math::{Aabb, Color, Vec3};
use crate::scene::primitive_rules::{self, Made};
use crate::scene::{
    Aggregate, AggregateKind, Camera, Instance, Light, LightKind, Node, Projection, Scene,
    SceneBuilder, SceneSink, ShadingRules, Surface, SurfaceId, Transform, TreeBuilder,
};
use crate::shapes::{Patch, Shape};

/// From the centre of the bounds toward the eye (normalised when used).
pub const FRAME_EYE_DIRECTION: Vec3 = Vec3::new(1.0, 1.0, 2.0);
/// From lit points toward the framing light (normalised when used).
pub const FRAME_LIGHT_DIRECTION: Vec3 = Vec3::new(2.0, 3.0, 1.0);
/// The framing camera's vertical field of view, degrees.
pub const FRAME_FOV: f32 = 45.0;
/// Definitions of more faces than this ask for a grid rather than a list
/// (a request, as Rayshade's `grid` is: glint builds the `--accel` scheme
/// for every object either way).
const GRID_ABOVE: usize = 4096;

/// The surface of a face coloured `c`: white plastic (Rayshade's default
/// surface) with diffuse `c`. Grey 0.6, the default's diffuse, gives the
/// default surface itself.
pub fn colour_surface(c: Color) -> Surface {
    Surface {
        diffuse: c,
        ..Surface::default_surface()
    }
}

/// A camera on `bounds` (see the file's comment); the default camera for
/// empty bounds.
pub fn frame(bounds: &Aabb) -> Camera {
    if bounds.is_empty() || !(bounds.min.is_finite() && bounds.max.is_finite()) {
        return Camera::default();
    }
    let centre = (bounds.min + bounds.max) * 0.5;
    let radius = (bounds.max - bounds.min).length() * 0.5;
    let radius = if radius > 0.0 { radius } else { 1.0 };
    // The sphere fits the cone of half-angle fov/2 at this distance; 5 %
    // more leaves a margin of background around it.
    let half = (FRAME_FOV * 0.5).to_radians();
    let distance = radius / half.sin() * 1.05;
    Camera {
        from: centre + FRAME_EYE_DIRECTION.normalize() * distance,
        at: centre,
        up: Vec3::Y,
        angle: FRAME_FOV,
        hither: 0.0,
        projection: Projection::Nff,
        ..Camera::default()
    }
}

/// The light a framed mesh gets.
pub fn frame_light() -> Light {
    Light {
        kind: LightKind::Directional {
            direction: FRAME_LIGHT_DIRECTION.normalize(),
        },
        color: Color::ONE,
        casts_shadows: true,
    }
}

/// A mesh file read: the scene and the warnings (`FILE: ...`; the front end says they are warnings).
pub struct MeshScene {
    pub scene: Scene,
    pub warnings: Vec<String>,
}

/// Collects a mesh file's faces and surfaces.
pub(crate) struct MeshBuilder {
    file: String,
    builder: TreeBuilder,
    faces: Vec<Node>,
    colour_surfaces: HashMap<[u32; 3], SurfaceId>,
    dropped: usize,
    first_dropped: Option<(usize, String)>,
    pub warnings: Vec<String>,
}

impl MeshBuilder {
    pub fn new(file: &str) -> MeshBuilder {
        let mut builder = TreeBuilder::new(file);
        builder.rules(ShadingRules::Rayshade);
        MeshBuilder {
            file: file.to_string(),
            builder,
            faces: Vec::new(),
            colour_surfaces: HashMap::new(),
            dropped: 0,
            first_dropped: None,
            warnings: Vec::new(),
        }
    }

    /// Room for `faces` faces, at most what the file could hold.
    pub fn reserve(&mut self, faces: usize) {
        self.faces.reserve(faces);
    }

    /// A surface of the file's own (an OBJ material).
    pub fn surface(&mut self, surface: Surface) -> SurfaceId {
        self.builder.surface(surface)
    }

    /// The shared surface of colour `c`, made on its first use.
    pub fn colour(&mut self, c: Color) -> SurfaceId {
        let key = c.to_array().map(f32::to_bits);
        if let Some(&id) = self.colour_surfaces.get(&key) {
            return id;
        }
        let id = self.builder.surface(colour_surface(c));
        self.colour_surfaces.insert(key, id);
        id
    }

    /// The default surface (a face with no colour or material).
    pub fn default_surface(&mut self) -> SurfaceId {
        self.colour(Surface::default_surface().diffuse)
    }

    /// A face of `vertices`, smooth when every vertex has a non-zero
    /// normal; `line` (or element number) says where it was for the
    /// warning about dropped faces.
    pub fn face(
        &mut self,
        vertices: Vec<Vec3>,
        normals: Option<Vec<Vec3>>,
        surface: SurfaceId,
        line: usize,
    ) {
        let units: Option<Vec<Vec3>> =
            normals.and_then(|n| n.into_iter().map(unit_normal).collect());
        let made = match units {
            Some(normals) if normals.len() == vertices.len() => {
                primitive_rules::polygon(vertices.clone()).map(|_| {
                    Made::One(Shape::Patch(Box::new(Patch {
                        vertices,
                        normals,
                        uvs: None,
                    })))
                })
            }
            _ => primitive_rules::polygon(vertices),
        };
        match made {
            Ok(made) => self.faces.push(made.into_node(Some(surface))),
            Err(why) => {
                self.dropped += 1;
                if self.first_dropped.is_none() {
                    self.first_dropped = Some((line, why.why));
                }
            }
        }
    }

    /// The scene: the faces as one definition named `name`, instanced
    /// once, framed and lit.
    pub fn finish(mut self, name: &str, place: &str) -> MeshScene {
        if let Some((line, why)) = &self.first_dropped {
            self.warnings.push(format!(
                "{}: {} degenerate face{} dropped (the first at {place} {line}: {why})",
                self.file,
                self.dropped,
                if self.dropped == 1 { "" } else { "s" }
            ));
        }
        if self.faces.is_empty() {
            self.warnings
                .push(format!("{}: the file holds no faces", self.file));
        }
        let kind = if self.faces.len() > GRID_ABOVE {
            let n = (self.faces.len() as f64).cbrt().ceil() as u32;
            AggregateKind::Grid([n; 3])
        } else {
            AggregateKind::List
        };
        let root = Node::Aggregate(Box::new(Aggregate {
            kind,
            children: std::mem::take(&mut self.faces),
            surface: None,
        }));
        let object = self.builder.define(Some(name), root);
        self.builder.add(Node::Instance(Box::new(Instance {
            object,
            transform: Transform::IDENTITY,
            surface: None,
            textures: Vec::new(),
        })));
        let camera = frame(&self.builder.scene().bounds());
        self.builder.view(&camera);
        self.builder.light(&frame_light());
        MeshScene {
            scene: self.builder.finish(),
            warnings: self.warnings,
        }
    }
}

/// The definition's name for a file: its stem.
pub(crate) fn object_name(path: &std::path::Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "mesh".to_string())
}

/// A colour from a file's numbers: integers above 1 are 0..255, anything
/// else 0..1 (OFF's two spellings; PLY says by the property's type).
pub(crate) fn colour_from_tokens(values: &[f32], integers: bool) -> Color {
    let scale = if integers && values.iter().any(|&v| v > 1.0) {
        1.0 / 255.0
    } else {
        1.0
    };
    Color::new(values[0] * scale, values[1] * scale, values[2] * scale)
}

/// The mean of the vertices' colours, the colour of a face whose file
/// colours its vertices (glint shades a face with one surface).
pub(crate) fn mean_colour(colours: impl Iterator<Item = Color>) -> Option<Color> {
    let (sum, n) = colours.fold((Color::ZERO, 0u32), |(s, n), c| (s + c, n + 1));
    (n > 0).then(|| sum / n as f32)
}

/// The whitespace-separated tokens of `s` with their 1-based columns (in
/// characters), for errors that name a column.
pub(crate) fn columns(s: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start: Option<(usize, usize)> = None;
    for (chars, (byte, c)) in s.char_indices().enumerate() {
        if c.is_whitespace() {
            if let Some((column, from)) = start.take() {
                out.push((column, &s[from..byte]));
            }
        } else if start.is_none() {
            start = Some((chars + 1, byte));
        }
    }
    if let Some((column, from)) = start {
        out.push((column, &s[from..]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn framing_puts_the_bounding_sphere_inside_the_view() {
        let b = Aabb::new(Vec3::new(-1.0, 0.0, 2.0), Vec3::new(3.0, 2.0, 4.0));
        let c = frame(&b);
        assert_eq!(c.at, Vec3::new(1.0, 1.0, 3.0));
        let r = (b.max - b.min).length() * 0.5;
        let d = (c.from - c.at).length();
        assert!(r / d < (22.5f32).to_radians().sin());
        assert!((c.from - c.at)
            .normalize()
            .abs_diff_eq(FRAME_EYE_DIRECTION.normalize(), 1e-6));
        assert_eq!(frame(&Aabb::EMPTY), Camera::default());
    }

    #[test]
    fn degenerate_faces_are_dropped_and_counted_once() {
        let mut m = MeshBuilder::new("t.off");
        let s = m.default_surface();
        m.face(vec![Vec3::ZERO, Vec3::X, Vec3::Y], None, s, 3);
        m.face(vec![Vec3::ZERO, Vec3::X, Vec3::X * 2.0], None, s, 4);
        m.face(vec![Vec3::ZERO, Vec3::X], None, s, 5);
        let MeshScene { scene, warnings } = m.finish("t", "line");
        assert_eq!(scene.tree_counts().primitives.polygon, 1);
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(warnings[0].contains("2 degenerate faces dropped (the first at line 4"));
        assert_eq!(scene.tree_counts().instances, 1);
        assert_eq!(scene.objects.len(), 1);
    }

    #[test]
    fn colours_share_surfaces_and_grey_is_the_default_surface() {
        let mut m = MeshBuilder::new("t.off");
        let a = m.colour(Color::new(1.0, 0.0, 0.0));
        let b = m.colour(Color::new(1.0, 0.0, 0.0));
        let d = m.default_surface();
        assert_eq!(a, b);
        assert_ne!(a, d);
        assert_eq!(
            colour_surface(Color::splat(0.6)),
            Surface::default_surface()
        );
    }

    #[test]
    fn a_zero_vertex_normal_makes_a_flat_face() {
        let mut m = MeshBuilder::new("t.off");
        let s = m.default_surface();
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y];
        m.face(p.clone(), Some(vec![Vec3::Z, Vec3::Z, Vec3::ZERO]), s, 1);
        m.face(p, Some(vec![Vec3::Z * 2.0; 3]), s, 2);
        let scene = m.finish("t", "line").scene;
        let counts = scene.tree_counts().primitives;
        assert_eq!((counts.polygon, counts.patch), (1, 1));
    }
}
