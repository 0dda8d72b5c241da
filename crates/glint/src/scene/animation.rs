//! Frames of an animation (Rayshade 16). Frame f starts at time
//! starttime + f·framelength; a scene at a frame is the same tree with
//! every time-varying transform (of objects and of textures) evaluated at
//! that time and frame and made still. Only transforms are animated
//! (3.1): camera, lights, surfaces and primitives stay as they are, so an
//! instance still shares its object's geometry at every frame.
//!
//! With the shutter open (`shutter` > 0), a frame keeps its time-varying
//! object transforms: the geometry moves them to each ray's time within
//! the shutter (motion blur); texture transforms are taken at the
//! frame's start.

use std::fmt;

use rayon::prelude::*;

use super::node::{Instance, Node};
use super::transform::{check, Transform};
use super::Scene;

/// A frame's transform that cannot be used: the frame, the time, and the
/// reason.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameError {
    pub frame: u32,
    pub time: f64,
    pub why: String,
}

impl fmt::Display for FrameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "frame {} (time {}): {}", self.frame, self.time, self.why)
    }
}

impl Scene {
    /// How many frames the scene asks for (`frames`, default 1).
    pub fn frame_count(&self) -> u32 {
        self.options.frames.unwrap_or(1).max(1)
    }

    /// When frame `frame` starts: starttime (default 0) + frame ·
    /// framelength (default 1).
    pub fn frame_time(&self, frame: u32) -> f64 {
        self.options.start_time.unwrap_or(0.0)
            + frame as f64 * self.options.frame_length.unwrap_or(1.0)
    }

    /// Whether any transform varies with time or frame.
    pub fn is_animated(&self) -> bool {
        let animated = |node: &Node| {
            let mut animated = false;
            visit(node, &mut |t: &Transform| animated |= t.animated.is_some());
            animated
        };
        // A big world is looked through over every core.
        self.objects.iter().any(|o| animated(&o.root)) || self.world.par_iter().any(animated)
    }

    /// Whether every transform can be used at frame `frame` (what
    /// `at_frame` would refuse), without making the frame's scene: so that
    /// a range of frames is checked before any is rendered.
    pub fn check_frame(&self, frame: u32) -> Result<(), FrameError> {
        let time = self.frame_time(frame);
        let mut failure = None;
        let mut look = |t: &Transform| {
            if t.animated.is_some() && failure.is_none() {
                if let Err(e) = t.at(time, frame).and_then(|m| check(&m)) {
                    failure = Some(FrameError {
                        frame,
                        time,
                        why: e.to_string(),
                    });
                }
            }
        };
        for o in &self.objects {
            visit(&o.root, &mut look);
        }
        for n in &self.world {
            visit(n, &mut look);
        }
        failure.map_or(Ok(()), Err)
    }

    /// Whether the shutter is open: rays spread over a time interval.
    pub fn has_shutter(&self) -> bool {
        self.options.shutter.is_some_and(|s| s > 0.0)
    }

    /// The times the shutter of the scene's frame is open, when it is.
    pub fn shutter_interval(&self) -> Option<(f64, f64)> {
        let start = self.frame_time(self.options.frame);
        self.options
            .shutter
            .filter(|s| *s > 0.0)
            .map(|s| (start, start + s))
    }

    /// The scene as frame `frame` shows it, every transform still at the
    /// frame's start, but for object transforms under an open shutter,
    /// which keep their motion (with their start value).
    pub fn at_frame(&self, frame: u32) -> Result<Scene, FrameError> {
        let time = self.frame_time(frame);
        let mut scene = self.clone();
        scene.options.frame = frame;
        let moving = self.has_shutter();
        let mut failure = None;
        let mut settle = |t: &mut Transform, object: bool| {
            if t.animated.is_none() || failure.is_some() {
                return;
            }
            match t.at(time, frame).and_then(|m| check(&m).map(|()| m)) {
                Ok(matrix) => {
                    *t = Transform {
                        matrix,
                        animated: if moving && object {
                            t.animated.take()
                        } else {
                            None
                        },
                    }
                }
                Err(e) => {
                    failure = Some(FrameError {
                        frame,
                        time,
                        why: e.to_string(),
                    })
                }
            }
        };
        for o in &mut scene.objects {
            visit_mut(&mut o.root, &mut settle);
        }
        for n in &mut scene.world {
            visit_mut(n, &mut settle);
        }
        match failure {
            Some(e) => Err(e),
            None => Ok(scene),
        }
    }
}

/// Every transform under `node`: instances' own and their textures'.
fn visit(node: &Node, f: &mut impl FnMut(&Transform)) {
    match node {
        Node::Primitive(_) => {}
        Node::Aggregate(a) => a.children.iter().for_each(|c| visit(c, f)),
        Node::Csg(c) => c.operands.iter().for_each(|o| visit(o, f)),
        Node::Instance(i) => instance_transforms(i).for_each(f),
    }
}

fn instance_transforms(i: &Instance) -> impl Iterator<Item = &Transform> {
    std::iter::once(&i.transform).chain(i.textures.iter().map(|t| &t.transform))
}

/// Every transform under `node`, told whether it is an object's (true)
/// or a texture's.
fn visit_mut(node: &mut Node, f: &mut impl FnMut(&mut Transform, bool)) {
    match node {
        Node::Primitive(_) => {}
        Node::Aggregate(a) => a.children.iter_mut().for_each(|c| visit_mut(c, f)),
        Node::Csg(c) => c.operands.iter_mut().for_each(|o| visit_mut(o, f)),
        Node::Instance(i) => {
            f(&mut i.transform, true);
            i.textures
                .iter_mut()
                .for_each(|t| f(&mut t.transform, false));
        }
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use glam::{DAffine3, DVec3};

    use super::*;
    use crate::scene::transform::{Animated, TransformError};
    use crate::scene::ObjectId;

    /// Moves along x by `speed` per unit of time, and along y by the frame.
    #[derive(Debug)]
    struct Slide {
        speed: f64,
    }

    impl Animated for Slide {
        fn at(&self, time: f64, frame: u32) -> Result<DAffine3, TransformError> {
            Ok(DAffine3::from_translation(DVec3::new(
                self.speed * time,
                frame as f64,
                0.0,
            )))
        }
    }

    fn sliding(speed: f64) -> Node {
        Node::Instance(Box::new(Instance {
            object: ObjectId(0),
            transform: Transform {
                matrix: DAffine3::IDENTITY,
                animated: Some(Arc::new(Slide { speed })),
            },
            surface: None,
            textures: Vec::new(),
        }))
    }

    fn translation(n: &Node) -> DVec3 {
        match n {
            Node::Instance(i) => {
                assert!(
                    i.transform.animated.is_none(),
                    "a frame's transform is still"
                );
                i.transform.matrix.translation
            }
            _ => panic!("an instance"),
        }
    }

    #[test]
    fn frames_start_at_starttime_plus_frame_lengths() {
        let mut s = Scene::default();
        assert_eq!(
            (s.frame_count(), s.frame_time(0), s.frame_time(2)),
            (1, 0.0, 2.0)
        );
        s.options.frames = Some(3);
        s.options.start_time = Some(0.5);
        s.options.frame_length = Some(2.0);
        // Spec 16's check: 0.5, 2.5, 4.5.
        assert_eq!([0, 1, 2].map(|f| s.frame_time(f)), [0.5, 2.5, 4.5]);
        assert_eq!(s.frame_count(), 3);
    }

    #[test]
    fn a_frame_evaluates_every_transform_at_its_time_and_frame() {
        let mut s = Scene::default();
        s.options.start_time = Some(-1.0);
        s.options.frame_length = Some(0.5);
        s.world = vec![sliding(2.0), Node::list(vec![sliding(1.0)])];
        assert!(s.is_animated());
        let f3 = s.at_frame(3).unwrap();
        assert!(!f3.is_animated());
        assert_eq!(translation(&f3.world[0]), DVec3::new(1.0, 3.0, 0.0));
        let Node::Aggregate(a) = &f3.world[1] else {
            panic!("a list")
        };
        assert_eq!(translation(&a.children[0]), DVec3::new(0.5, 3.0, 0.0));
        // The scene itself is left as it was.
        assert!(s.is_animated());
    }

    #[test]
    fn under_an_open_shutter_a_frame_keeps_its_object_motion() {
        let mut s = Scene::default();
        s.options.shutter = Some(0.5);
        s.options.frame_length = Some(2.0);
        s.world = vec![sliding(2.0)];
        let f1 = s.at_frame(1).unwrap();
        assert!(f1.is_animated() && f1.options.frame == 1);
        let Node::Instance(i) = &f1.world[0] else {
            panic!("an instance")
        };
        // The still value is the frame's start (time 2), the motion kept.
        assert_eq!(i.transform.matrix.translation, DVec3::new(4.0, 1.0, 0.0));
        assert_eq!(f1.shutter_interval(), Some((2.0, 2.5)));
        assert_eq!(Scene::default().shutter_interval(), None);
    }

    #[test]
    fn a_transform_that_collapses_at_a_frame_is_an_error_naming_it() {
        #[derive(Debug)]
        struct Shrink;
        impl Animated for Shrink {
            fn at(&self, time: f64, _: u32) -> Result<DAffine3, TransformError> {
                Ok(DAffine3::from_scale(DVec3::splat(1.0 - time)))
            }
        }
        let s = Scene {
            world: vec![Node::Instance(Box::new(Instance {
                object: ObjectId(0),
                transform: Transform {
                    matrix: DAffine3::IDENTITY,
                    animated: Some(Arc::new(Shrink)),
                },
                surface: None,
                textures: Vec::new(),
            }))],
            ..Scene::default()
        };
        assert!(s.at_frame(0).is_ok() && s.check_frame(0).is_ok());
        let e = s.at_frame(1).unwrap_err();
        assert_eq!(s.check_frame(1), Err(e.clone()));
        assert_eq!((e.frame, e.time), (1, 1.0));
        assert!(e.to_string().starts_with("frame 1 (time 1): "), "{e}");
    }
}
