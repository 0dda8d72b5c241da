//! NFF reader: temporary stand-in with the reader's interface.
use crate::scene::Scene;
#[derive(Clone, Debug, Default)]
pub struct NffOptions {
    pub lenient: bool,
}
#[derive(Clone, Debug)]
pub struct NffScene {
    pub scene: Scene,
    pub warnings: Vec<String>,
}
pub fn parse(_text: &str, _file: &str, _options: &NffOptions) -> crate::Result<NffScene> {
    Err(crate::Error::Invalid("no reader yet".into()))
}
pub fn read_path(_path: &std::path::Path, _options: &NffOptions) -> crate::Result<NffScene> {
    Err(crate::Error::Invalid("no reader yet".into()))
}
